package volvis.gui;

import com.formdev.flatlaf.FlatDarkLaf;
import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.Toolkit;
import java.awt.datatransfer.DataFlavor;
import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.io.File;
import java.io.IOException;
import java.io.InterruptedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ExecutionException;
import java.util.prefs.Preferences;
import javax.swing.AbstractAction;
import javax.swing.BorderFactory;
import javax.swing.JComponent;
import javax.swing.JFileChooser;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.JTabbedPane;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import javax.swing.SwingWorker;
import javax.swing.filechooser.FileNameExtensionFilter;
import javax.swing.Timer;
import javax.swing.TransferHandler;
import volvis.io.Png;
import volvis.io.VolumeIO;
import volvis.render.ModeDefinition;
import volvis.render.RenderMode;
import volvis.render.RenderSettings;
import volvis.render.RenderResult;

/**
 * The VolVis window: the 3D view on the left, tabs on the right (Load, Raycaster, Transfer function,
 * 2D transfer function), a status bar with the render time and frame rate. Loading and rendering run
 * in the background; the event thread only edits state and paints.
 */
public final class MainWindow extends JFrame {

    /** One render thread for all panes, so that they take turns (the dragged pane first). */
    final FrameScheduler scheduler = new FrameScheduler();
    final List<Pane> panes = new ArrayList<>();
    private Pane selected;
    /** The selected pane's state: what the panels edit. */
    final SelectedState state;
    /** The first pane's view and controller (the only ones in a single view). */
    final VolumeView view;
    final RenderController controller;
    final LoadPanel loadPanel;
    final RaycasterPanel raycasterPanel;
    final TransferFunctionPanel tfPanel;
    final TransferFunction2DPanel tf2dPanel;
    final ExplorePanel explorePanel;
    final JTabbedPane tabs = new JTabbedPane();
    private final JPanel paneGrid = new JPanel(new java.awt.GridLayout(1, 1, 2, 2));
    private final JLabel status = new JLabel("Starting...");
    private final JLabel timing = new JLabel(" ");
    /**
     * Fires when the selected pane has asked for a full-quality frame and shown none for {@link #SLOW_FRAME_MILLIS}:
     * the timings then say one is on its way, so that a slow setting (a cubic filter, a fine step) does not look idle.
     */
    private final javax.swing.Timer slowFrame = new javax.swing.Timer(SLOW_FRAME_MILLIS, e -> showRendering());
    static final int SLOW_FRAME_MILLIS = 500;
    final JMenu recentMenu = new JMenu("Open recent");
    private final Timer settle = new Timer(250, e -> forLinked(selectedOrFirst(), p -> p.controller.refine()));
    private final Timer player = new Timer(250, e -> playTick());
    private final java.util.concurrent.ExecutorService readAhead = java.util.concurrent.Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "volvis-read-ahead");
        t.setDaemon(true);
        return t;
    });
    final RecentFiles recent = RecentFiles.forUser();
    private final LoadController loads;
    private final ImageSaver saver;
    private boolean linkCameras = true;
    private ExplorePanel.TimeLink linkTime = ExplorePanel.TimeLink.OFF;
    private boolean linkTransferFunctions;
    private boolean playing;

    private MainWindow() {
        super("VolVis");
        // closing asks first when edits are unsaved (closeWindow)
        setDefaultCloseOperation(JFrame.DO_NOTHING_ON_CLOSE);
        addWindowListener(new java.awt.event.WindowAdapter() {
            @Override
            public void windowClosing(java.awt.event.WindowEvent e) {
                closeWindow();
            }
        });
        slowFrame.setRepeats(false);
        Pane first = new Pane(scheduler, 0);
        panes.add(first);
        selected = first;
        state = new SelectedState(first.state);
        view = first.view;
        controller = first.controller;
        paneGrid.add(first.component);
        loadPanel = new LoadPanel(state, this::showOpenDialog, this::load);
        loads = new LoadController(loadPanel, new LoadController.Host() {
            @Override
            public void status(String text) {
                status.setText(text);
            }

            @Override
            public void loaded(Path file) {
                String problem = recent.add(file);
                updateRecentMenu();
                if (problem != null) {
                    status.setText(status.getText() + "; " + problem);
                }
            }

            @Override
            public void shown(Pane pane) {
                // a new file starts with its step's histogram, as the Explore tab's scope box then says
                if (pane == selected) {
                    scopeOverSteps = false;
                }
                joinLinkedTime(pane);
            }

            @Override
            public void missing(Path file) {
                // a listed file deleted or moved since: off the list
                recent.remove(file);
                updateRecentMenu();
            }

            @Override
            public void error(String title, String message) {
                reportError(MainWindow.this, title, message);
            }
        });
        saver = new ImageSaver(this, () -> selected, () -> panes, recent, status::setText);
        raycasterPanel = new RaycasterPanel(state);
        raycasterPanel.setPlaneListener(this::facePlane);
        tfPanel = new TransferFunctionPanel(state);
        tf2dPanel = new TransferFunction2DPanel(state);
        tfPanel.setStatus(status::setText);
        tf2dPanel.setStatus(status::setText);
        explorePanel = new ExplorePanel(state, new Explorer());
        // a new speed takes effect while the steps play, not only at the next Play
        explorePanel.speed.addChangeListener(e -> player.setDelay(playDelay()));
        // every tab title whole, on two rows if need be, rather than some scrolled out of sight
        tabs.setTabLayoutPolicy(JTabbedPane.WRAP_TAB_LAYOUT);
        tabs.addTab("Load", loadPanel);
        tabs.addTab("Explore", new JScrollPane(explorePanel));
        tabs.addTab("Raycaster", new JScrollPane(raycasterPanel));
        tabs.addTab("Transfer function", tfPanel);
        tabs.addTab("2D transfer function", tf2dPanel);
        cycleTabsInOrder(tabs);
        tabs.setPreferredSize(new Dimension(PANEL_WIDTH, 640));
        tabs.setMinimumSize(new Dimension(300, 200));
        paneGrid.setMinimumSize(new Dimension(200, 200));
        split.setLeftComponent(paneGrid);
        split.setRightComponent(tabs);
        // the view takes what the window gains or loses; the panel keeps its width
        split.setResizeWeight(1.0);
        split.setContinuousLayout(true);
        split.addComponentListener(new java.awt.event.ComponentAdapter() {
            @Override
            public void componentResized(java.awt.event.ComponentEvent e) {
                // the panel keeps its width at every size and every start; the view takes the rest
                placeDivider();
            }
        });
        split.addPropertyChangeListener(JSplitPane.DIVIDER_LOCATION_PROPERTY, e -> {
            // the user dragged the divider: that width is the panel's from now on
            if (!placing && tabs.isVisible() && split.getWidth() > 0) {
                panelWidth = Math.max(200, split.getWidth() - split.getDividerSize() - split.getDividerLocation());
            }
        });
        JPanel statusBar = new JPanel(new BorderLayout());
        statusBar.setBorder(BorderFactory.createEmptyBorder(3, 8, 3, 8));
        status.setName("status");
        // a long message is cut at the bar's end: the pointer on it reads it whole
        status.addPropertyChangeListener("text", e -> status.setToolTipText(status.getText()));
        timing.setName("timing");
        statusBar.add(status, BorderLayout.CENTER);
        statusBar.add(timing, BorderLayout.EAST);
        getContentPane().add(split, BorderLayout.CENTER);
        getContentPane().add(statusBar, BorderLayout.SOUTH);
        setJMenuBar(WindowActions.menus(this));
        setTransferHandler(new FileDrop());
        settle.setRepeats(false);
        wire(first);
        updateRecentMenu();
        pack();
        setSize(initialSize(java.awt.GraphicsEnvironment.getLocalGraphicsEnvironment().getMaximumWindowBounds()));
        setLocationByPlatform(true);
    }

    /**
     * Ctrl+Page Down and Ctrl+Page Up (anywhere in the panel), and Right and Left on the tab titles, go to the next and
     * the previous tab through all five in order, round again after the last: with the titles on two rows, Swing's own
     * keys stayed in the row of the tab shown. Call it once the tabs are added.
     */
    static void cycleTabsInOrder(JTabbedPane t) {
        int mod = java.awt.event.InputEvent.CTRL_DOWN_MASK;
        javax.swing.KeyStroke nextKey = javax.swing.KeyStroke.getKeyStroke(java.awt.event.KeyEvent.VK_PAGE_DOWN, mod);
        javax.swing.KeyStroke previousKey = javax.swing.KeyStroke.getKeyStroke(java.awt.event.KeyEvent.VK_PAGE_UP, mod);
        javax.swing.Action next = new javax.swing.AbstractAction() {
            @Override
            public void actionPerformed(java.awt.event.ActionEvent e) {
                t.setSelectedIndex((t.getSelectedIndex() + 1) % t.getTabCount());
            }
        };
        javax.swing.Action previous = new javax.swing.AbstractAction() {
            @Override
            public void actionPerformed(java.awt.event.ActionEvent e) {
                t.setSelectedIndex((t.getSelectedIndex() + t.getTabCount() - 1) % t.getTabCount());
            }
        };
        t.getActionMap().put("volvis-next-tab", next);
        t.getActionMap().put("volvis-previous-tab", previous);
        javax.swing.InputMap ancestor = t.getInputMap(javax.swing.JComponent.WHEN_ANCESTOR_OF_FOCUSED_COMPONENT);
        javax.swing.InputMap focused = t.getInputMap(javax.swing.JComponent.WHEN_FOCUSED);
        for (javax.swing.InputMap m : new javax.swing.InputMap[] {ancestor, focused}) {
            m.put(nextKey, "volvis-next-tab");
            m.put(previousKey, "volvis-previous-tab");
        }
        focused.put(javax.swing.KeyStroke.getKeyStroke(java.awt.event.KeyEvent.VK_RIGHT, 0), "volvis-next-tab");
        focused.put(javax.swing.KeyStroke.getKeyStroke(java.awt.event.KeyEvent.VK_LEFT, 0), "volvis-previous-tab");
        for (int i = 0; i < t.getTabCount(); i++) {
            if (t.getComponentAt(i) instanceof JScrollPane sp) {
                // a scroll pane's own Ctrl+Page Down and Up (scrolling sideways) would keep the tab keys from its controls
                javax.swing.InputMap m = sp.getInputMap(javax.swing.JComponent.WHEN_ANCESTOR_OF_FOCUSED_COMPONENT);
                m.put(nextKey, "none");
                m.put(previousKey, "none");
            }
        }
    }

    /** The size the window opens at: 1240 x 780, or the screen's usable area where that is smaller (a 1366 x 768 laptop). */
    static Dimension initialSize(java.awt.Rectangle usable) {
        return new Dimension(Math.min(1240, usable.width), Math.min(780, usable.height));
    }

    /** Listens to a pane: its state, its camera, its frames' timing, clicks that select it, its keys. */
    private void wire(Pane p) {
        p.state.addListener(change -> {
            if (!panes.contains(p)) {
                // a pane taken away: its gradient may still arrive (a shared computation), and nothing is to be drawn
                return;
            }
            switch (change) {
                case DATASET -> {
                    Dataset d = p.state.dataset();
                    if (playing && playGroup.contains(p) && p.everShown && !java.util.Objects.equals(d.file(), p.lastFile)) {
                        // another file opened into a pane that plays (Play pressed while it loaded): the run it played is gone
                        stopPlaying();
                    }
                    p.remember(d);
                    updateShownSources();
                    forgetDerivatives(p, d.derivatives());
                    if (d.gradient() == null) {
                        d.derivatives().onProgress(f -> gradientProgress(p, d, f));
                    } else if (p == selected && !loads.isLoading() && p.histogramLoading == null) {
                        // a step that brought its gradient: the bar of the gradient it replaced (cancelled, so it never
                        // reports its end) goes
                        loadPanel.showIdle();
                    }
                    if (!p.everShown || !java.util.Objects.equals(d.file(), p.lastFile)) {
                        // a new dataset: its default view (another field or step of the same one keeps the camera)
                        p.view.resetCamera(d.volume(), d.source() != null ? d.source().anatomicalFrame() : null);
                        volvis.render.Slice.Axis plane = p.state.settings().slicerGridPlane();
                        if (plane != null && p.view.turnToPlane(plane, d.volume())) {
                            // the slicer on a grid plane: the new file's view faces it (the frame is asked for below), and linked
                            // views each face that plane of their own file
                            alsoFacing(p, plane);
                        }
                        p.everShown = true;
                        p.lastFile = d.file();
                        if (linkCameras) {
                            forLinked(p, q -> q.controller.requestFrame(false));
                        }
                    } else {
                        p.view.showBox(d.volume());
                    }
                    String windowFor = d.file() + "#" + d.field();
                    if (!windowFor.equals(p.windowFor)) {
                        // a window of values set on another file or field means nothing here: the new one's from its data (set
                        // once the camera is the new file's, so that the frame it asks for is of the view that stays)
                        p.windowFor = windowFor;
                        if (!p.state.settings().window().automatic()) {
                            p.state.setSettings(p.state.settings().toBuilder().window(volvis.render.ColourWindow.AUTO).build());
                        }
                    }
                    // interactive while the steps play, full quality otherwise
                    p.controller.requestFrame(p.state.isAdjusting());
                    if (p == selected) {
                        updateTitle();
                    }
                }
                case ADJUSTING -> {
                    if (p.state.isAdjusting()) {
                        p.controller.requestFrame(true);
                    } else {
                        p.controller.refine();
                    }
                }
                case GRADIENT -> {
                    // the gradient arrived or failed: its progress bar goes (a load's own bar stays)
                    if (p == selected && !loads.isLoading()) {
                        loadPanel.showIdle();
                    }
                    p.controller.requestFrame();
                }
                default -> p.controller.requestFrame();
            }
            Dataset shown = p.state.dataset();
            if (shown != null && (change == ViewerState.Change.DATASET || change == ViewerState.Change.SETTINGS)) {
                RenderSettings rs = p.state.settings();
                p.view.showSlice(shown.volume(), rs.slice(), rs.mode().definition().samples() != ModeDefinition.Samples.ON_THE_SLICE);
                p.view.showCrop(shown.volume(), rs.crop());
            }
            if (shown != null && change != ViewerState.Change.ADJUSTING && change != ViewerState.Change.TRANSFER_FUNCTION_2D) {
                p.view.showLegend(volvis.io.ColourLegend.of(shown.volume(), shown.transferFunction(), p.state.settings()));
            }
        });
        p.view.setCameraListener(interacting -> cameraMoved(p, interacting));
        p.view.addMouseListener(new java.awt.event.MouseAdapter() {
            @Override
            public void mousePressed(java.awt.event.MouseEvent e) {
                select(p);
            }
        });
        p.controller.setWaitingListener(why -> {
            if (p == selected) {
                status.setText(why);
                // no frame is shown: the last one's timing and stage would say otherwise
                timing.setText("no image");
            }
        });
        p.controller.setRequestListener(full -> {
            if (p != selected) {
                return;
            }
            if (full) {
                slowFrame.restart();
            } else {
                // an interaction (or the wait for the gradient) supersedes the full frame
                slowFrame.stop();
            }
        });
        p.controller.setStatsListener(s -> {
            if (s != null) {
                p.frameShown(s);
            }
            if (p != selected) {
                return;
            }
            if (s == null || !s.interactive()) {
                // the full frame has come (or failed); an interactive one still in flight says nothing of it
                slowFrame.stop();
            }
            if (s == null) {
                timing.setText("render failed");
                return;
            }
            timing.setText(String.format(Locale.ROOT, "%d x %d  ·  %.0f ms  ·  %.1f fps  ·  %s", s.width(), s.height(),
                    s.millis(), s.framesPerSecond(), s.stage()));
        });
        WindowActions.installKeys(this, p.view);
    }

    /** The latest gradient progress in thousandths not yet shown, or −1: progress is shown at most once per event-thread turn. */
    private final java.util.concurrent.atomic.AtomicInteger gradientShown = new java.util.concurrent.atomic.AtomicInteger(-1);

    /**
     * Shows the gradient's progress on the Load tab's bar, unless a load uses the bar. Called on the event thread when the
     * computation is asked for (shown at once, so that the bar names it however soon it ends), then from its worker threads.
     */
    private void gradientProgress(Pane p, Dataset d, double f) {
        int permille = (int) Math.round(1000 * f);
        if (SwingUtilities.isEventDispatchThread()) {
            showGradientProgress(p, d, permille);
            return;
        }
        if (gradientShown.getAndSet(permille) >= 0) {
            return;
        }
        SwingUtilities.invokeLater(() -> showGradientProgress(p, d, gradientShown.getAndSet(-1)));
    }

    private void showGradientProgress(Pane p, Dataset d, int permille) {
        if (loads.isLoading() || p != selected || p.state.dataset() != d) {
            return;
        }
        if (permille >= 1000) {
            loadPanel.showIdle();
        } else {
            loadPanel.showBackground("Computing the gradient of " + d.title(), permille / 1000.0);
        }
    }

    /**
     * Pane {@code p} now shows {@code now}: the gradient of what it showed before stops computing if
     * no pane shows that any more (a file opened over one whose gradient was still on its way).
     */
    private void forgetDerivatives(Pane p, Derivatives now) {
        Derivatives old = p.derivatives;
        p.derivatives = now;
        if (old == null || old == now) {
            return;
        }
        for (Pane q : panes) {
            Dataset o = q.state.dataset();
            if (o != null && o.derivatives() == old) {
                return;
            }
        }
        old.cancel();
    }

    private Pane selectedOrFirst() {
        return selected != null ? selected : panes.get(0);
    }

    /** Runs {@code action} for {@code p} and, with linked cameras, for every other pane. */
    private void forLinked(Pane p, java.util.function.Consumer<Pane> action) {
        if (linkCameras) {
            for (Pane q : new ArrayList<>(panes)) {
                action.accept(q);
            }
        } else {
            action.accept(p);
        }
    }

    private void cameraMoved(Pane p, boolean interacting) {
        if (interacting && !p.viewDragging) {
            p.viewDragging = true;
            p.controller.setPriority(true);
            forLinked(p, q -> q.state.setAdjusting(true));
        } else if (!interacting && p.viewDragging) {
            p.viewDragging = false;
            p.controller.setPriority(false);
            forLinked(p, q -> q.state.setAdjusting(false));
            return;
        }
        forLinked(p, q -> q.controller.requestFrame(true));
        if (!interacting) {
            settle.restart();
        }
    }

    /** The side panel's width at start and after showing it again. */
    static final int PANEL_WIDTH = 430;
    private final JSplitPane split = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT);

    private int panelWidth = PANEL_WIDTH;
    private boolean placing;

    private void placeDivider() {
        if (split.getWidth() <= 0 || !tabs.isVisible()) {
            return;
        }
        placing = true;
        try {
            split.setDividerLocation(Math.max(200, split.getWidth() - split.getDividerSize() - panelWidth));
        } finally {
            placing = false;
        }
    }

    /** Hides or shows the side panel (View > Side panel, F9): hidden, the view has the whole window. */
    void setSidePanelVisible(boolean on) {
        if (on == tabs.isVisible()) {
            return;
        }
        tabs.setVisible(on);
        split.setDividerSize(on ? new JSplitPane().getDividerSize() : 0);
        if (on) {
            placeDivider();
        }
        split.revalidate();
        SwingUtilities.invokeLater(() -> panes.forEach(p -> p.controller.requestFrame(false)));
    }

    boolean isSidePanelVisible() {
        return tabs.isVisible();
    }

    /** Makes {@code p} the pane the panels edit and files open into. */
    void select(Pane p) {
        if (p == selected) {
            return;
        }
        selected.setSelected(false);
        slowFrame.stop();
        selected = p;
        p.setSelected(panes.size() > 1);
        state.select(p.state);
        updateTitle();
        Dataset d = p.state.dataset();
        // a load's progress stays until it ends (it names its own outcome)
        if (d != null && !loads.isLoading()) {
            status.setText(d.label());
        }
    }

    Pane selectedPane() {
        return selected;
    }

    private void updateTitle() {
        Dataset d = selected.state.dataset();
        setTitle(d == null || d.file() == null ? "VolVis" : d.title() + " — VolVis");
    }

    /**
     * {@link #setPaneCount} as the user asks for it (the Explore tab's layout, View > Compare): the panes that would
     * close (the last ones, whichever is selected) take their own edited transfer functions with them, so the window
     * asks first, as Open does; No keeps them, and the layout box says so.
     */
    void choosePaneCount(int n) {
        List<Pane> staying = panes.subList(0, Math.min(n, panes.size()));
        List<String> losing = new ArrayList<>();
        for (int i = n; i < panes.size(); i++) {
            if (panes.get(i).losesUnsavedEdits(staying)) {
                Dataset d = panes.get(i).state.dataset();
                losing.add(paneName(i) + " pane" + (d != null ? " (" + d.title() + ")" : ""));
            }
        }
        if (!losing.isEmpty() && isShowing() && JOptionPane.showConfirmDialog(this, unsavedPanesMessage(losing), "Unsaved edits",
                JOptionPane.YES_NO_OPTION, JOptionPane.WARNING_MESSAGE) != JOptionPane.YES_OPTION) {
            explorePanel.showLayout(panes.size());
            return;
        }
        setPaneCount(n);
    }

    /** Where pane {@code i} sits in the layout of {@link #panes}: "right" of two, "bottom left" of four. */
    String paneName(int i) {
        return panes.size() == 2 ? (i == 0 ? "left" : "right")
                : panes.size() == 4 ? new String[] {"top left", "top right", "bottom left", "bottom right"}[i] : "pane " + (i + 1);
    }

    /** "The right pane (impact-b.pvd) would close with unsaved transfer-function edits. Close it anyway?" */
    static String unsavedPanesMessage(List<String> panes) {
        return panes.size() == 1 ? "The " + panes.get(0) + " would close with unsaved transfer-function edits. Close it anyway?"
                : "The " + String.join(", the ", panes) + " would close with unsaved transfer-function edits. Close them anyway?";
    }

    /** Shows one, two (side by side) or four (2 x 2) panes; new panes start with the selected pane's dataset. */
    void setPaneCount(int n) {
        if (n != 1 && n != 2 && n != 4) {
            throw new IllegalArgumentException("1, 2 or 4 panes: " + n);
        }
        while (panes.size() > n) {
            Pane gone = panes.remove(panes.size() - 1);
            if (gone == selected) {
                select(panes.get(0));
            }
            // a pane that is gone reads nothing more, is asked for no frames by shared transfer functions, lets its
            // gradient stop if no other pane shows it, and hands a file still loading for it to the selected pane
            gone.cancelReads();
            gone.state.release();
            gone.controller.retire();
            updateShownSources();
            if (gone == playLead) {
                stopPlaying();
            } else if (playGroup.contains(gone)) {
                List<Pane> rest = new ArrayList<>(playGroup);
                rest.remove(gone);
                playGroup = rest;
            }
            forgetDerivatives(gone, null);
            loads.paneRemoved(gone, selected);
            paneGrid.remove(gone.component);
        }
        Dataset template = selected.state.dataset();
        while (panes.size() < n) {
            Pane p = new Pane(scheduler, panes.size());
            panes.add(p);
            wire(p);
            if (linkCameras) {
                // turning with the selected pane, framed (until it shows a file of its own) on the selected pane's volume
                p.view.useCamera(selected.view.camera().linkedTo(selected.view.camera()));
            }
            p.state.setSettings(selected.state.settings());
            if (template != null) {
                // the same step, with transfer functions of its own unless they are linked
                p.lastFile = template.file();
                p.everShown = true;
                if (!linkCameras) {
                    p.view.useCamera(selected.view.camera().copy());
                }
                p.view.showBox(template.volume());
                p.state.setDataset(linkTransferFunctions ? template
                        : template.withTransferFunctions(template.transferFunction().unnamedCopy(),
                                new volvis.tf.TransferFunction2D(template.transferFunction2D().widgets())));
            }
            paneGrid.add(p.component);
        }
        ((java.awt.GridLayout) paneGrid.getLayout()).setRows(n == 4 ? 2 : 1);
        ((java.awt.GridLayout) paneGrid.getLayout()).setColumns(n == 1 ? 1 : 2);
        for (Pane p : panes) {
            p.setSelected(n > 1 && p == selected);
        }
        explorePanel.showLayout(n);
        paneGrid.revalidate();
        paneGrid.repaint();
        // the panes changed size: new frames for all
        SwingUtilities.invokeLater(() -> panes.forEach(p -> p.controller.requestFrame(false)));
    }

    void setLinkCameras(boolean on) {
        linkCameras = on;
        ViewCamera shared = selected.view.camera();
        for (Pane p : panes) {
            if (p != selected) {
                // each pane keeps framing its own volume: linked, it turns, zooms and pans with the selected one
                p.view.useCamera(on ? p.view.camera().linkedTo(shared) : p.view.camera().copy());
                p.controller.requestFrame(false);
            }
        }
        volvis.render.Slice.Axis plane = selected.state.settings().slicerGridPlane();
        if (on && plane != null) {
            // linked again in the slicer on a grid plane: each pane faces that plane of its own file, as when it was chosen
            alsoFacing(selected, plane);
        }
    }

    boolean camerasLinked() {
        return linkCameras;
    }

    void setLinkTime(ExplorePanel.TimeLink link) {
        linkTime = link;
        Dataset d = selected.state.dataset();
        if (d != null) {
            followTime(d.step());
        }
    }

    void setLinkTransferFunctions(boolean on) {
        Dataset d = selected.state.dataset();
        if (on && d != null && isShowing()) {
            // linking gives the other panes of the field the selected pane's functions: theirs, if edited, would be lost
            boolean unsaved = false;
            for (Pane p : panes) {
                Dataset q = p.state.dataset();
                unsaved |= p != selected && q != null && q.field().equals(d.field()) && q.transferFunction() != d.transferFunction()
                        && (q.transferFunction().hasUnsavedEdits() || q.transferFunction2D().hasUnsavedEdits());
            }
            if (unsaved && JOptionPane.showConfirmDialog(this, "Another pane's transfer functions of " + d.field()
                    + " have unsaved edits, which linking replaces with this pane's. Link anyway?", "Unsaved edits",
                    JOptionPane.YES_NO_OPTION, JOptionPane.WARNING_MESSAGE) != JOptionPane.YES_OPTION) {
                explorePanel.linkTransferFunctions.setSelected(false);
                return;
            }
        }
        linkTransferFunctions = on;
        if (d == null) {
            return;
        }
        for (Pane p : panes) {
            Dataset q = p.state.dataset();
            if (p == selected || q == null || !q.field().equals(d.field())) {
                continue;
            }
            if (on) {
                p.state.setDataset(q.withTransferFunctions(d.transferFunction(), d.transferFunction2D()));
            } else if (q.transferFunction() == d.transferFunction()) {
                p.state.setDataset(q.withTransferFunctions(d.transferFunction().unnamedCopy(),
                        new volvis.tf.TransferFunction2D(d.transferFunction2D().widgets())));
            }
        }
    }

    /** Shows field {@code field} of step {@code step} of what pane {@code p} shows, reading in the background. */
    void showFieldStep(Pane p, String field, int step) {
        Dataset cur = p.state.dataset();
        if (cur == null || cur.source() == null || step < 0 || step >= cur.source().steps()
                || (cur.field().equals(field) && cur.step() == step)) {
            return;
        }
        if (p.stepLoading != null && !p.stepLoading.isDone()) {
            p.stepLoading.cancel(true);
        }
        volvis.io.Dataset source = cur.source();
        volvis.tf.TransferFunction t1 = p.transferFunction(field);
        volvis.tf.TransferFunction2D t2 = p.transferFunction2D(field);
        if (linkTransferFunctions) {
            for (Pane q : panes) {
                Dataset o = q.state.dataset();
                if (q != p && o != null && o.field().equals(field)) {
                    t1 = o.transferFunction();
                    t2 = o.transferFunction2D();
                    break;
                }
            }
        }
        boolean overSteps = cur.histogram() != cur.volume().histogram() || (p == selected && scopeOverSteps);
        volvis.volume.Histogram known = p.overSteps(field);
        volvis.tf.TransferFunction tf = t1;
        volvis.tf.TransferFunction2D tf2 = t2;
        boolean fromCache = source instanceof volvis.io.CachedDataset c && c.isCached(field, step);
        // stepping with shading computes each step's gradient with it; without, no step needs one
        boolean gradientNow = p.state.settings().needsGradient() && cur.derivatives().failure() == null;
        if (!fromCache && !playing && p == selected) {
            status.setText("Reading " + field + ", step " + step + "...");
        }
        SwingWorker<Dataset, Void> w = new SwingWorker<>() {
            @Override
            protected Dataset doInBackground() throws Exception {
                volvis.volume.Histogram h = known;
                if (overSteps && h == null) {
                    h = DatasetLoader.histogramOverSteps(source, field, f -> setProgress((int) (50 * f)));
                }
                return DatasetLoader.forStep(source, field, step, tf, tf2, overSteps ? h : null, gradientNow,
                        f -> setProgress(50 + (int) (50 * f)));
            }

            @Override
            protected void done() {
                if (p.stepLoading != this) {
                    return;
                }
                // done: its result is the pane's to keep, not the worker's (a step left behind would keep its gradient alive)
                p.stepLoading = null;
                try {
                    Dataset d = get();
                    if (overSteps) {
                        p.setOverSteps(source, field, d.histogram());
                    }
                    p.state.setDataset(d);
                    // the status names what the selected pane shows: each step as it plays, not a pane that followed
                    if (p == selected) {
                        status.setText(d.label());
                    }
                    readAhead(d);
                } catch (CancellationException | InterruptedException e) {
                    // superseded by a newer step
                } catch (ExecutionException e) {
                    Throwable c = e.getCause();
                    if (c instanceof InterruptedIOException) {
                        return;
                    }
                    stopPlaying();
                    status.setText("Could not read " + field + " at step " + step);
                    reportError(MainWindow.this, "Cannot read step", c.getMessage() != null ? c.getMessage() : c.toString());
                    explorePanel.show(selected.state.dataset());
                }
            }
        };
        p.stepLoading = w;
        w.execute();
    }

    /** Reads the next step of what {@code d} shows into the dataset's cache, so that stepping on is quick. */
    private void readAhead(Dataset d) {
        volvis.io.Dataset source = d.source();
        if (source == null || source.steps() < 2) {
            return;
        }
        int next = (d.step() + 1) % source.steps();
        String field = d.field();
        readAhead.execute(() -> {
            // queued behind others: not worth reading once no pane shows that file any more
            if (!shownSources.contains(source)) {
                return;
            }
            try {
                source.read(field, next, volvis.io.LoadProgress.NONE);
            } catch (IOException | RuntimeException ignored) {
                // read ahead is a guess; the step's own read reports any fault
            }
        });
    }

    /** A task behind every read-ahead queued so far: done once they have all had their turn (for tests). */
    java.util.concurrent.Future<?> readAheadsDone() {
        return readAhead.submit(() -> { });
    }

    /** The sources the panes show, for the read-ahead thread (replaced, never changed, on the event thread). */
    private volatile java.util.Set<volvis.io.Dataset> shownSources = java.util.Set.of();

    private void updateShownSources() {
        java.util.Set<volvis.io.Dataset> s = java.util.Collections.newSetFromMap(new java.util.IdentityHashMap<>());
        for (Pane p : panes) {
            Dataset d = p.state.dataset();
            if (d != null && d.source() != null) {
                s.add(d.source());
            }
        }
        shownSources = java.util.Collections.unmodifiableSet(s);
    }

    private boolean scopeOverSteps;

    /** The other panes follow the selected pane's step, by index or by time value. */
    private void followTime(int step) {
        followTime(selected, step);
    }

    /** The panes other than {@code lead} follow its step {@code step}, by index or by time value. */
    private void followTime(Pane lead, int step) {
        Dataset d = lead.state.dataset();
        if (linkTime == ExplorePanel.TimeLink.OFF || d == null || d.source() == null) {
            return;
        }
        for (Pane p : panes) {
            Dataset q = p.state.dataset();
            if (p == lead || q == null || q.source() == null) {
                continue;
            }
            showFieldStep(p, q.field(), linkedStep(d, step, q));
        }
    }

    /** The step of {@code q} linked to step {@code step} of {@code d}: the same index (clamped), or the nearest time. */
    private int linkedStep(Dataset d, int step, Dataset q) {
        if (linkTime == ExplorePanel.TimeLink.INDEX) {
            return Math.min(step, q.source().steps() - 1);
        }
        double t = d.source().times()[step];
        double[] times = q.source().times();
        int target = 0;
        for (int s = 0; s < times.length; s++) {
            if (Math.abs(times[s] - t) < Math.abs(times[target] - t)) {
                target = s;
            }
        }
        return target;
    }

    /**
     * A file opened into {@code pane} while time steps are linked joins the others' step (the first other pane's that has
     * steps), so that linked panes agree from the start, as they do after any step change.
     */
    private void joinLinkedTime(Pane pane) {
        Dataset q = pane.state.dataset();
        if (linkTime == ExplorePanel.TimeLink.OFF || q == null || q.source() == null) {
            return;
        }
        for (Pane p : panes) {
            Dataset d = p.state.dataset();
            if (p != pane && d != null && d.source() != null) {
                int target = linkedStep(d, d.step(), q);
                if (target != q.step()) {
                    showFieldStep(pane, q.field(), target);
                }
                return;
            }
        }
    }

    void setPlaying(boolean on) {
        Dataset d = selected.state.dataset();
        if (on == playing) {
            return;
        }
        if (on && (d == null || d.source() == null || d.source().steps() < 2)) {
            explorePanel.showStopped();
            return;
        }
        playing = on;
        // interactive frames while the steps go by, the full frame when they stop: in the panes marked at the start,
        // whichever is selected or linked by then
        if (on) {
            playLead = selected;
            playGroup = linkTime == ExplorePanel.TimeLink.OFF ? List.of(selected) : new ArrayList<>(panes);
        }
        for (Pane p : playGroup) {
            p.state.setAdjusting(on);
        }
        if (!on) {
            playGroup = List.of();
            playLead = null;
        }
        if (on) {
            player.setDelay(playDelay());
            player.setInitialDelay(0);
            player.start();
        } else {
            player.stop();
            explorePanel.showStopped();
            Dataset cur = selected.state.dataset();
            if (cur != null) {
                status.setText(cur.label());
            }
        }
    }

    boolean isPlaying() {
        return playing;
    }

    /** The time between steps at the speed the Explore tab says, in milliseconds. */
    int playDelay() {
        double perSecond = ((Number) explorePanel.speed.getValue()).doubleValue();
        return (int) Math.max(15, 1000 / perSecond);
    }

    /** The time between steps being played, in milliseconds. */
    int playerDelay() {
        return player.getDelay();
    }

    /** The panes that show interactive frames while the steps play. */
    private List<Pane> playGroup = List.of();
    /**
     * The pane whose steps play, the one selected when Play was pressed: selecting another one meanwhile (to look at its
     * settings) does not hand the playing over to it; null when nothing plays.
     */
    private Pane playLead;

    private void stopPlaying() {
        if (playing) {
            setPlaying(false);
        }
    }

    private void playTick() {
        Pane lead = playLead;
        Dataset d = lead != null ? lead.state.dataset() : null;
        if (d == null || d.source() == null || d.source().steps() < 2) {
            // nothing left to play: a file of one step opened into the pane, or the pane gone
            stopPlaying();
            return;
        }
        // the last step is still being read, or not yet drawn in a pane that plays: wait rather than pile up, so that the
        // step the Explore tab names is the one on screen and no step is passed over unseen when frames are slower than
        // the speed asks
        for (Pane p : playGroup) {
            Dataset shown = p.state.dataset();
            boolean reading = p.stepLoading != null && !p.stepLoading.isDone();
            if (reading || (shown != null && !p.controller.hasShown(shown.volume()))) {
                return;
            }
        }
        int next = d.step() + 1;
        if (next >= d.source().steps()) {
            if (!explorePanel.loop.isSelected()) {
                stopPlaying();
                return;
            }
            next = 0;
        }
        showFieldStep(lead, d.field(), next);
        followTime(lead, next);
    }

    /** What the Explore tab asks of the window, for the selected pane. */
    private final class Explorer implements ExplorePanel.Explorer {
        @Override
        public void showField(String field) {
            Dataset d = selected.state.dataset();
            if (d != null) {
                showFieldStep(selected, field, d.step());
            }
        }

        @Override
        public void showStep(int step) {
            Dataset d = selected.state.dataset();
            if (d != null) {
                showFieldStep(selected, d.field(), step);
                followTime(step);
            }
        }

        @Override
        public void setPlaying(boolean on) {
            MainWindow.this.setPlaying(on);
        }

        @Override
        public void setHistogramOverSteps(boolean on) {
            scopeOverSteps = on;
            Pane p = selected;
            Dataset d = p.state.dataset();
            // back to this step before every step was read: that read is not wanted any more
            if (!on && p.cancelHistogramRead()) {
                status.setText("Histogram over all steps cancelled");
                if (!loads.isLoading()) {
                    loadPanel.showIdle();
                }
            }
            if (d == null || d.source() == null) {
                return;
            }
            if (!on) {
                p.state.setDataset(d.withHistogram(d.volume().histogram()));
                return;
            }
            volvis.volume.Histogram known = p.overSteps(d.field());
            if (known != null) {
                p.state.setDataset(d.withHistogram(known));
                return;
            }
            if (p.histogramLoading != null) {
                return; // already reading every step
            }
            status.setText("Reading every step of " + d.field() + " for its histogram...");
            if (!loads.isLoading()) {
                loadPanel.showBackground("Histogram over all steps", 0);
            }
            SwingWorker<volvis.volume.Histogram, Void> w = new SwingWorker<>() {
                @Override
                protected volvis.volume.Histogram doInBackground() throws Exception {
                    return DatasetLoader.histogramOverSteps(d.source(), d.field(), f -> setProgress((int) (100 * f)));
                }

                @Override
                protected void done() {
                    // cancelled (the scope turned back, another file opened in the pane, the window closed): nothing to show
                    if (p.histogramLoading != this) {
                        return;
                    }
                    p.histogramLoading = null;
                    if (!loads.isLoading()) {
                        loadPanel.showIdle();
                    }
                    try {
                        volvis.volume.Histogram h = get();
                        p.setOverSteps(d.source(), d.field(), h);
                        Dataset now = p.state.dataset();
                        if (scopeOverSteps && p == selected && now.field().equals(d.field()) && now.source() == d.source()) {
                            p.state.setDataset(now.withHistogram(h));
                        }
                        status.setText("Histogram of " + d.field() + " over " + d.source().steps() + " steps");
                    } catch (CancellationException | InterruptedException e) {
                        status.setText("Histogram over all steps cancelled");
                    } catch (ExecutionException e) {
                        Throwable c = e.getCause();
                        if (c instanceof InterruptedIOException) {
                            return;
                        }
                        reportError(MainWindow.this, "Histogram over all steps", c.getMessage() != null ? c.getMessage() : c.toString());
                    }
                }
            };
            w.addPropertyChangeListener(e -> {
                if ("progress".equals(e.getPropertyName()) && p.histogramLoading == w && !loads.isLoading()) {
                    loadPanel.showBackground("Histogram over all steps", (Integer) e.getNewValue() / 100.0);
                }
            });
            p.histogramLoading = w;
            w.execute();
        }

        @Override
        public void setLayout(int n) {
            choosePaneCount(n);
        }

        @Override
        public void setLinkCameras(boolean on) {
            MainWindow.this.setLinkCameras(on);
        }

        @Override
        public void setLinkTime(ExplorePanel.TimeLink link) {
            MainWindow.this.setLinkTime(link);
        }

        @Override
        public void setLinkTransferFunctions(boolean on) {
            MainWindow.this.setLinkTransferFunctions(on);
        }
    }

    /** Opens the window on {@code file}, or on the built-in phantom when it is null. */
    public static void open(Path file) {
        SwingUtilities.invokeLater(() -> {
            MainWindow w = create(file);
            // the application ends with its window, whatever threads OpenGL or the renderer keep
            w.exitOnClose = true;
            w.setVisible(true);
        });
    }

    /** Creates (but does not show) a window and starts loading; event thread only. */
    static MainWindow create(Path file) {
        installLookAndFeel();
        MainWindow w = new MainWindow();
        w.loadDefault();
        if (file != null) {
            // the phantom's frames would have compiled the ray loops; the file cancels them
            Warmup.start();
            w.load(file);
        }
        return w;
    }

    private static boolean lafInstalled;

    private static void installLookAndFeel() {
        if (!lafInstalled) {
            lafInstalled = true;
            FlatDarkLaf.setup();
            // wrapped tab rows stay where they are when a tab on another row is chosen (Swing moves that row next to
            // the page, so the tabs jump under the pointer)
            javax.swing.UIManager.put("TabbedPane.rotateTabRuns", false);
        }
    }

    /** Shows a one-line error in a dialog over {@code parent}. */
    static void reportError(Component parent, String title, String message) {
        JOptionPane.showMessageDialog(parent, message, title, JOptionPane.ERROR_MESSAGE);
    }

    /** The folder the file dialogs start in. */
    static File lastFolder() {
        return RecentFiles.forUser().lastFolder();
    }

    /** Turns the selected pane (every pane, when their cameras are linked) to face the slicer's plane {@code axis}. */
    void facePlane(volvis.render.Slice.Axis axis) {
        Dataset d = selected.state.dataset();
        if (d == null) {
            return;
        }
        if (!selected.view.turnToPlane(axis, d.volume())) {
            return;
        }
        alsoFacing(selected, axis);
        selected.view.cameraTurned();
        if (linkCameras) {
            panes.forEach(p -> p.controller.requestFrame(false));
        }
    }

    /**
     * With cameras linked, the panes other than {@code p}, which has just faced plane {@code axis} of its file, face that
     * plane of theirs: files stored in other frames (a head in RAS beside a simulation) are each seen face on, where the
     * turn shared from each one's reset view left all but one edge on.
     */
    private void alsoFacing(Pane p, volvis.render.Slice.Axis axis) {
        if (!linkCameras) {
            return;
        }
        for (Pane q : panes) {
            Dataset o = q.state.dataset();
            if (q != p && o != null) {
                q.view.turnToPlaneAlso(axis, o.volume());
            }
        }
    }

    /**
     * Back to the default view (of every pane, when their cameras are linked): in the slicer showing a plane of the grid,
     * the view facing that plane.
     */
    void resetView() {
        volvis.render.Slice.Axis plane = selected.state.settings().slicerGridPlane();
        if (plane != null && selected.state.dataset() != null) {
            facePlane(plane);
            return;
        }
        selected.view.resetView();
        if (linkCameras) {
            panes.forEach(p -> p.controller.requestFrame(false));
        }
    }

    void setMode(RenderMode m) {
        RenderSettings before = state.settings();
        RenderSettings after = before.toBuilder().mode(m).build();
        state.setSettings(after);
        if (RaycasterPanel.turnsToPlane(before, after)) {
            facePlane(after.slice().axis());
        }
    }

    private void loadDefault() {
        loads.load(null, selected);
    }

    /**
     * Opens {@code file} into the selected pane in the background; its dataset stays until the new one
     * has loaded. With unsaved transfer-function edits in that pane, asks first.
     */
    void load(Path file) {
        if (selected.hasUnsavedEdits() && isShowing() && JOptionPane.showConfirmDialog(this,
                "The transfer functions of " + current() + " have unsaved edits. Open " + file.getFileName() + " anyway?",
                "Unsaved edits", JOptionPane.YES_NO_OPTION, JOptionPane.WARNING_MESSAGE) != JOptionPane.YES_OPTION) {
            return;
        }
        stopPlaying();
        loads.load(file, selected);
    }

    /** Closes the window (File > Close, Ctrl+W, the window's close box), asking first if edits are unsaved. */
    void closeWindow() {
        boolean unsaved = panes.stream().anyMatch(Pane::hasUnsavedEdits);
        if (unsaved && JOptionPane.showConfirmDialog(this, "Some transfer functions have unsaved edits. Close anyway?",
                "Unsaved edits", JOptionPane.YES_NO_OPTION, JOptionPane.WARNING_MESSAGE) != JOptionPane.YES_OPTION) {
            return;
        }
        dispose();
        if (exitOnClose) {
            System.exit(0);
        }
    }

    /** True for the application's window: closing it ends the program. */
    private boolean exitOnClose;

    /** The status bar's text (what tests report when they time out). */
    String statusText() {
        return status.getText();
    }

    /** The frame timings' text (the status bar's right-hand part). */
    String timingText() {
        return timing.getText();
    }

    private void showRendering() {
        String last = timing.getText();
        int at = last.indexOf(RENDERING);
        timing.setText((at >= 0 ? last.substring(0, at) : last.isBlank() ? "" : last + "  ·  ") + RENDERING);
    }

    /** What the timings add while a slow full-quality frame renders. */
    static final String RENDERING = "rendering full quality...";

    private String current() {
        Dataset d = selected.state.dataset();
        return d != null ? d.title() : "nothing";
    }

    void showOpenDialog() {
        JFileChooser fc = new JFileChooser(recent.lastFolder());
        List<String> exts = VolumeIO.EXTENSIONS;
        String description = "Volumes and series (" + String.join(", ", exts.stream().map(x -> "*." + x).toList()) + ", folders)";
        fc.setFileFilter(new javax.swing.filechooser.FileFilter() {
            @Override
            public boolean accept(java.io.File f) {
                // the extension as VolumeIO sees it, so that "head.nii.gz" counts as .nii.gz
                return f.isDirectory() || exts.contains(VolumeIO.extension(f.toPath()));
            }

            @Override
            public String getDescription() {
                return description;
            }
        });
        // a folder of numbered files opens as a series
        fc.setFileSelectionMode(JFileChooser.FILES_AND_DIRECTORIES);
        if (fc.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
            // the folder the user went to is the next dialog's, whether or not the file in it opens
            recent.setLastFolder(fc.getCurrentDirectory().toPath());
            load(fc.getSelectedFile().toPath());
        }
    }

    void updateRecentMenu() {
        recentMenu.removeAll();
        List<Path> files = recent.list();
        for (Path p : files) {
            // the name, and its folder's where two entries share a name; the whole path as the tip
            String name = String.valueOf(p.getFileName());
            boolean twin = files.stream().filter(q -> name.equals(String.valueOf(q.getFileName()))).count() > 1;
            javax.swing.JMenuItem item = WindowActions.item(twin && p.getParent() != null ? name + "  (" + p.getParent() + ")" : name,
                    0, null, () -> load(p));
            item.setToolTipText(p.toString());
            recentMenu.add(item);
        }
        recentMenu.setEnabled(!files.isEmpty());
        loadPanel.setRecent(files);
    }

    /** File > Save image: the dialogs, then the PNG. */
    void askSaveImage() {
        saver.ask();
    }

    /** Writes the selected pane's view as a {@code w} x {@code h} PNG in the background; returns the worker. */
    SwingWorker<Void, Void> saveImage(Path out, int w, int h) {
        return saver.save(out, w, h);
    }

    /** Writes every pane as one PNG with the labels; returns the worker. */
    SwingWorker<Void, Void> saveComparison(Path out) {
        return saver.saveComparison(out);
    }

    @Override
    public void dispose() {
        loads.cancel();
        player.stop();
        slowFrame.stop();
        for (Pane p : panes) {
            p.cancelReads();
            p.controller.close();
        }
        scheduler.close();
        readAhead.shutdownNow();
        super.dispose();
    }

    /** Opens a file dropped onto the window. */
    private final class FileDrop extends TransferHandler {
        @Override
        public boolean canImport(TransferSupport s) {
            return s.isDataFlavorSupported(DataFlavor.javaFileListFlavor);
        }

        @Override
        public boolean importData(TransferSupport s) {
            try {
                @SuppressWarnings("unchecked")
                List<File> files = (List<File>) s.getTransferable().getTransferData(DataFlavor.javaFileListFlavor);
                if (files.isEmpty()) {
                    return false;
                }
                load(files.get(0).toPath());
                return true;
            } catch (Exception e) {
                return false;
            }
        }
    }
}
