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
import volvis.render.RenderMode;
import volvis.render.RenderResult;

/**
 * The VolVis window: the 3D view on the left, tabs on the right (Load, Raycaster, Transfer function,
 * 2D transfer function), a status bar with the render time and frame rate. Loading and rendering run
 * in the background; the event thread only edits state and paints.
 */
public final class MainWindow extends JFrame {
    private static final int MAX_RECENT = 8;
    private static volatile Path lastFolder;

    final ViewerState state = new ViewerState();
    final VolumeView view = new VolumeView();
    final RenderController controller = new RenderController(state, view);
    final LoadPanel loadPanel;
    final RaycasterPanel raycasterPanel;
    final TransferFunctionPanel tfPanel;
    final TransferFunction2DPanel tf2dPanel;
    final JTabbedPane tabs = new JTabbedPane();
    private final JLabel status = new JLabel("Starting...");
    private final JLabel timing = new JLabel(" ");
    private final JMenu recentMenu = new JMenu("Open recent");
    private final Timer settle = new Timer(250, e -> controller.requestFrame(false));
    private SwingWorker<Dataset, Void> loading;
    private boolean viewDragging;

    private MainWindow() {
        super("VolVis");
        setDefaultCloseOperation(JFrame.DISPOSE_ON_CLOSE);
        loadPanel = new LoadPanel(state, this::showOpenDialog, this::load);
        raycasterPanel = new RaycasterPanel(state);
        tfPanel = new TransferFunctionPanel(state);
        tf2dPanel = new TransferFunction2DPanel(state);
        tabs.setTabLayoutPolicy(JTabbedPane.SCROLL_TAB_LAYOUT);
        tabs.addTab("Load", loadPanel);
        tabs.addTab("Raycaster", new JScrollPane(raycasterPanel));
        tabs.addTab("Transfer function", tfPanel);
        tabs.addTab("2D transfer function", tf2dPanel);
        tabs.setPreferredSize(new Dimension(430, 640));
        JSplitPane split = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, view, tabs);
        split.setResizeWeight(1.0);
        split.setContinuousLayout(true);
        JPanel statusBar = new JPanel(new BorderLayout());
        statusBar.setBorder(BorderFactory.createEmptyBorder(3, 8, 3, 8));
        status.setName("status");
        timing.setName("timing");
        statusBar.add(status, BorderLayout.CENTER);
        statusBar.add(timing, BorderLayout.EAST);
        getContentPane().add(split, BorderLayout.CENTER);
        getContentPane().add(statusBar, BorderLayout.SOUTH);
        setJMenuBar(menus());
        installKeys();
        setTransferHandler(new FileDrop());
        settle.setRepeats(false);

        state.addListener(change -> {
            switch (change) {
                case DATASET -> {
                    view.resetCamera(state.dataset().volume());
                    controller.requestFrame(false);
                }
                case ADJUSTING -> controller.requestFrame(state.isAdjusting());
                default -> controller.requestFrame();
            }
        });
        view.setCameraListener(interacting -> {
            if (interacting && !viewDragging) {
                viewDragging = true;
                state.setAdjusting(true);
            } else if (!interacting && viewDragging) {
                viewDragging = false;
                state.setAdjusting(false);
                return;
            }
            if (interacting) {
                controller.requestFrame(true);
            } else {
                controller.requestFrame(true);
                settle.restart();
            }
        });
        controller.setStatsListener(s -> {
            if (s == null) {
                timing.setText("render failed");
                return;
            }
            timing.setText(String.format(Locale.ROOT, "%d x %d  ·  %.0f ms  ·  %.1f fps  ·  %s", s.width(), s.height(),
                    s.millis(), s.framesPerSecond(), s.interactive() ? "interactive (k = " + state.settings().jump() + ")" : "full quality"));
        });
        updateRecentMenu();
        pack();
        setSize(new Dimension(1240, 780));
        split.setDividerLocation(1240 - 450);
        setLocationByPlatform(true);
    }

    /** Opens the window on {@code file}, or on the built-in phantom when it is null. */
    public static void open(Path file) {
        SwingUtilities.invokeLater(() -> {
            MainWindow w = create(file);
            // the application ends with its window, whatever threads OpenGL or the renderer keep
            w.setDefaultCloseOperation(JFrame.EXIT_ON_CLOSE);
            w.setVisible(true);
        });
    }

    /** Creates (but does not show) a window and starts loading; event thread only. */
    static MainWindow create(Path file) {
        installLookAndFeel();
        MainWindow w = new MainWindow();
        w.loadDefault();
        if (file != null) {
            w.load(file);
        }
        return w;
    }

    private static boolean lafInstalled;

    private static void installLookAndFeel() {
        if (!lafInstalled) {
            lafInstalled = true;
            FlatDarkLaf.setup();
        }
    }

    /** Shows a one-line error in a dialog over {@code parent}. */
    static void reportError(Component parent, String title, String message) {
        JOptionPane.showMessageDialog(parent, message, title, JOptionPane.ERROR_MESSAGE);
    }

    static File lastFolder() {
        Path p = lastFolder;
        return p != null ? p.toFile() : new File(System.getProperty("user.dir"));
    }

    private JMenuBar menus() {
        int mod = Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx();
        JMenuBar bar = new JMenuBar();
        JMenu file = new JMenu("File");
        file.setMnemonic(KeyEvent.VK_F);
        file.add(item("Open...", KeyStroke.getKeyStroke(KeyEvent.VK_O, mod), this::showOpenDialog));
        file.add(recentMenu);
        file.add(item("Save image...", KeyStroke.getKeyStroke(KeyEvent.VK_S, mod), this::saveImage));
        file.addSeparator();
        file.add(item("Close", KeyStroke.getKeyStroke(KeyEvent.VK_W, mod),
                () -> dispatchEvent(new java.awt.event.WindowEvent(this, java.awt.event.WindowEvent.WINDOW_CLOSING))));
        bar.add(file);
        JMenu viewMenu = new JMenu("View");
        viewMenu.setMnemonic(KeyEvent.VK_V);
        viewMenu.add(item("Reset view", KeyStroke.getKeyStroke(KeyEvent.VK_R, mod), view::resetView));
        viewMenu.addSeparator();
        String[] names = {"Slicer", "MIP", "Compositing", "2D transfer function"};
        for (RenderMode m : RenderMode.values()) {
            viewMenu.add(item(names[m.ordinal()], KeyStroke.getKeyStroke(KeyEvent.VK_1 + m.ordinal(), mod), () -> setMode(m)));
        }
        bar.add(viewMenu);
        return bar;
    }

    private static JMenuItem item(String text, KeyStroke key, Runnable action) {
        JMenuItem i = new JMenuItem(text);
        i.setAccelerator(key);
        i.addActionListener(e -> action.run());
        return i;
    }

    /** Plain keys in the view: 1 to 4 switch modes, R or Home resets the view. */
    private void installKeys() {
        JComponent c = view;
        for (RenderMode m : RenderMode.values()) {
            c.getInputMap(JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(KeyEvent.VK_1 + m.ordinal(), 0), "mode-" + m.label());
            c.getActionMap().put("mode-" + m.label(), action(() -> setMode(m)));
        }
        c.getInputMap(JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(KeyEvent.VK_R, 0), "reset");
        c.getInputMap(JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(KeyEvent.VK_HOME, 0), "reset");
        c.getActionMap().put("reset", action(view::resetView));
    }

    private static AbstractAction action(Runnable r) {
        return new AbstractAction() {
            @Override
            public void actionPerformed(ActionEvent e) {
                r.run();
            }
        };
    }

    void setMode(RenderMode m) {
        state.setSettings(state.settings().withMode(m));
    }

    private void loadDefault() {
        startLoad(null);
    }

    /** Opens {@code file} in the background; the current dataset stays until it has loaded. */
    void load(Path file) {
        startLoad(file);
    }

    private void startLoad(Path file) {
        if (loading != null && !loading.isDone()) {
            loading.cancel(true);
        }
        String what = file != null ? file.getFileName().toString() : "the built-in head phantom";
        status.setText("Loading " + what + "...");
        loadPanel.progress.setValue(0);
        loadPanel.progress.setString("Loading " + what);
        loadPanel.cancel.setEnabled(true);
        SwingWorker<Dataset, Void> worker = new SwingWorker<>() {
            @Override
            protected Dataset doInBackground() throws Exception {
                return file != null ? DatasetLoader.load(file, f -> setProgress((int) (100 * f)))
                        : DatasetLoader.defaultDataset(f -> setProgress((int) (100 * f)));
            }

            @Override
            protected void done() {
                if (loading != this) {
                    return;
                }
                loadPanel.cancel.setEnabled(false);
                loadPanel.progress.setValue(0);
                loadPanel.progress.setString("");
                try {
                    Dataset d = get();
                    state.setDataset(d);
                    status.setText(d.title() + " loaded");
                    if (file != null) {
                        remember(file);
                    }
                } catch (CancellationException e) {
                    status.setText("Loading cancelled; " + current() + " stays");
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                } catch (ExecutionException e) {
                    Throwable c = e.getCause();
                    if (c instanceof InterruptedIOException) {
                        status.setText("Loading cancelled; " + current() + " stays");
                        return;
                    }
                    String msg = c instanceof OutOfMemoryError ? what + ": not enough memory (" + c.getMessage() + ")"
                            : (c.getMessage() != null ? c.getMessage() : c.toString());
                    status.setText("Could not open " + what + "; " + current() + " stays");
                    reportError(MainWindow.this, "Cannot open file", msg);
                }
            }
        };
        worker.addPropertyChangeListener(e -> {
            if ("progress".equals(e.getPropertyName())) {
                loadPanel.progress.setValue(10 * (Integer) e.getNewValue());
            }
        });
        for (var l : loadPanel.cancel.getActionListeners()) {
            loadPanel.cancel.removeActionListener(l);
        }
        loadPanel.cancel.addActionListener(e -> worker.cancel(true));
        loading = worker;
        worker.execute();
    }

    private String current() {
        return state.dataset() != null ? state.dataset().title() : "nothing";
    }

    private void showOpenDialog() {
        JFileChooser fc = new JFileChooser(lastFolder());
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
            load(fc.getSelectedFile().toPath());
        }
    }

    private void remember(Path file) {
        Path abs = file.toAbsolutePath().normalize();
        lastFolder = abs.getParent();
        List<Path> list = new ArrayList<>(recent());
        list.remove(abs);
        list.add(0, abs);
        while (list.size() > MAX_RECENT) {
            list.remove(list.size() - 1);
        }
        try {
            prefs().put("recent", String.join("\n", list.stream().map(Path::toString).toList()));
        } catch (RuntimeException ignored) {
            // preferences are a convenience: without a writable store the list lives for this session only
        }
        updateRecentMenu();
    }

    private static Preferences prefs() {
        return Preferences.userRoot().node("volvis");
    }

    private static List<Path> recent() {
        List<Path> out = new ArrayList<>();
        try {
            for (String s : prefs().get("recent", "").split("\n")) {
                if (!s.isBlank()) {
                    out.add(Path.of(s));
                }
            }
        } catch (RuntimeException ignored) {
            // unreadable preferences: no recent files
        }
        return out;
    }

    private void updateRecentMenu() {
        recentMenu.removeAll();
        List<Path> files = recent();
        for (Path p : files) {
            recentMenu.add(item(p.getFileName().toString(), null, () -> load(p)));
        }
        recentMenu.setEnabled(!files.isEmpty());
        loadPanel.setRecent(files);
    }

    private void saveImage() {
        VolumeView.ShownFrame shown = view.currentFrame();
        Dataset d = state.dataset();
        if (shown == null || d == null) {
            return;
        }
        RenderResult r = shown.result();
        String answer = (String) JOptionPane.showInputDialog(this, "Image size in pixels (width x height):", "Save image",
                JOptionPane.QUESTION_MESSAGE, null, null, r.width() + " x " + r.height());
        if (answer == null) {
            return;
        }
        String[] parts = answer.toLowerCase(Locale.ROOT).split("[x*, ]+");
        int w;
        int h;
        try {
            w = Integer.parseInt(parts[0].trim());
            h = parts.length > 1 ? Integer.parseInt(parts[1].trim()) : w;
        } catch (NumberFormatException | ArrayIndexOutOfBoundsException e) {
            reportError(this, "Save image", "'" + answer + "' is not a size such as 1024 x 768");
            return;
        }
        if (w < 1 || h < 1 || w > 16384 || h > 16384) {
            reportError(this, "Save image", "the size must lie between 1 and 16384 pixels a side");
            return;
        }
        JFileChooser fc = new JFileChooser(lastFolder());
        fc.setFileFilter(new FileNameExtensionFilter("PNG images", "png"));
        fc.setSelectedFile(new File(lastFolder(), "volvis.png"));
        if (fc.showSaveDialog(this) != JFileChooser.APPROVE_OPTION) {
            return;
        }
        Path out0 = fc.getSelectedFile().toPath();
        Path out = out0.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".png") ? out0
                : out0.resolveSibling(out0.getFileName() + ".png");
        saveImage(out, w, h);
    }

    /** Writes the current view as a {@code w} x {@code h} PNG in the background; returns the worker. */
    SwingWorker<Void, Void> saveImage(Path out, int w, int h) {
        VolumeView.ShownFrame shown = view.currentFrame();
        // the transfer functions are copied here, on the event thread, not read by the worker
        var scene = RenderController.snapshot(state.dataset());
        RenderResult r = shown.result();
        VolumeView.ShownFrame cam = new VolumeView.ShownFrame(null, shown.modelview(),
                rescaleProjection(shown.projection(), r.width() / (double) r.height(), w / (double) h));
        var settings = state.settings();
        status.setText("Saving " + out.getFileName() + "...");
        SwingWorker<Void, Void> worker = new SwingWorker<>() {
            @Override
            protected Void doInBackground() throws Exception {
                RenderResult still = (!r.interactive() && w == r.width() && h == r.height()) ? r
                        : controller.renderStill(scene, settings, cam, w, h);
                Png.write(still, out);
                return null;
            }

            @Override
            protected void done() {
                try {
                    get();
                    status.setText("Saved " + out);
                } catch (Exception e) {
                    Throwable c = e instanceof ExecutionException ? e.getCause() : e;
                    status.setText("Could not save " + out.getFileName());
                    reportError(MainWindow.this, "Save image", c.getMessage());
                }
            }
        };
        worker.execute();
        return worker;
    }

    /** The projection for another aspect ratio, same vertical field of view. */
    private static double[] rescaleProjection(double[] p, double oldAspect, double newAspect) {
        double[] q = p.clone();
        q[0] = p[0] * oldAspect / newAspect;
        return q;
    }

    @Override
    public void dispose() {
        if (loading != null) {
            loading.cancel(true);
        }
        controller.close();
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
