package volvis.gui;

import java.awt.Toolkit;
import java.awt.event.ActionEvent;
import java.awt.event.KeyEvent;
import javax.swing.AbstractAction;
import javax.swing.JComponent;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.KeyStroke;
import volvis.render.RenderMode;

/** The window's menus and the keys of its views, each calling one method of the window. */
final class WindowActions {
    private WindowActions() {
    }

    static JMenuBar menus(MainWindow w) {
        int mod = Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx();
        JMenuBar bar = new JMenuBar();
        JMenu file = new JMenu("File");
        file.setMnemonic(KeyEvent.VK_F);
        file.add(item("Open...", KeyEvent.VK_O, KeyStroke.getKeyStroke(KeyEvent.VK_O, mod), w::showOpenDialog));
        w.recentMenu.setMnemonic(KeyEvent.VK_R);
        file.add(w.recentMenu);
        file.add(item("Save image...", KeyEvent.VK_S, KeyStroke.getKeyStroke(KeyEvent.VK_S, mod), w::askSaveImage));
        file.addSeparator();
        // one window: closing it quits, after the same question about unsaved edits
        Runnable close = () -> w.dispatchEvent(new java.awt.event.WindowEvent(w, java.awt.event.WindowEvent.WINDOW_CLOSING));
        file.add(item("Close", KeyEvent.VK_C, KeyStroke.getKeyStroke(KeyEvent.VK_W, mod), close));
        JMenuItem quit = item("Quit", KeyEvent.VK_Q, KeyStroke.getKeyStroke(KeyEvent.VK_Q, mod), close);
        quit.setName("menu-quit");
        file.add(quit);
        bar.add(file);
        bar.add(UndoKeys.menu(w.tabs, w.tfPanel, w.tf2dPanel));
        JMenu viewMenu = new JMenu("View");
        viewMenu.setMnemonic(KeyEvent.VK_V);
        viewMenu.add(item("Reset view", KeyEvent.VK_R, KeyStroke.getKeyStroke(KeyEvent.VK_R, mod), w::resetView));
        javax.swing.JCheckBoxMenuItem panel = new javax.swing.JCheckBoxMenuItem("Side panel", true);
        panel.setMnemonic(KeyEvent.VK_P);
        panel.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_F9, 0));
        panel.addActionListener(e -> w.setSidePanelVisible(panel.isSelected()));
        viewMenu.add(panel);
        viewMenu.addSeparator();
        // one mark, on the selected pane's mode: set as the menu opens, so that the Raycaster tab's choice shows here too
        javax.swing.ButtonGroup modes = new javax.swing.ButtonGroup();
        java.util.Map<RenderMode, javax.swing.JRadioButtonMenuItem> byMode = new java.util.EnumMap<>(RenderMode.class);
        for (RenderMode m : RenderMode.values()) {
            javax.swing.JRadioButtonMenuItem it = new javax.swing.JRadioButtonMenuItem(m.displayName());
            it.setName("menu-mode-" + m.label());
            // the mode's digit as its letter too, as its key in the view
            if (m.key() <= 9) {
                it.setMnemonic(KeyEvent.VK_0 + m.key());
            }
            it.setAccelerator(modeKey(m, mod));
            it.addActionListener(e -> w.setMode(m));
            modes.add(it);
            byMode.put(m, it);
            viewMenu.add(it);
        }
        viewMenu.addMenuListener(onOpen(() -> byMode.get(w.state.settings().mode()).setSelected(true)));
        viewMenu.addSeparator();
        JMenu compare = new JMenu("Compare");
        compare.setMnemonic(KeyEvent.VK_C);
        // one mark, on the layout shown: set as the menu opens, so that the Explore tab's choice shows here too
        javax.swing.ButtonGroup layouts = new javax.swing.ButtonGroup();
        java.util.Map<Integer, javax.swing.JRadioButtonMenuItem> byCount = new java.util.LinkedHashMap<>();
        for (Object[] l : new Object[][] {{1, "Single view", KeyEvent.VK_S}, {2, "Side by side (1 x 2)", KeyEvent.VK_B},
            {4, "Four panes (2 x 2)", KeyEvent.VK_F}}) {
            int n = (Integer) l[0];
            javax.swing.JRadioButtonMenuItem it = new javax.swing.JRadioButtonMenuItem((String) l[1]);
            it.setMnemonic((Integer) l[2]);
            it.addActionListener(e -> w.choosePaneCount(n));
            layouts.add(it);
            byCount.put(n, it);
            compare.add(it);
        }
        compare.addMenuListener(onOpen(() -> {
            javax.swing.JRadioButtonMenuItem shown = byCount.get(w.panes.size());
            if (shown != null) {
                shown.setSelected(true);
            }
        }));
        compare.addSeparator();
        javax.swing.JCheckBoxMenuItem link = new javax.swing.JCheckBoxMenuItem("Link cameras", true);
        link.setMnemonic(KeyEvent.VK_L);
        link.addActionListener(e -> {
            w.explorePanel.linkCameras.setSelected(link.isSelected());
            w.setLinkCameras(link.isSelected());
        });
        w.explorePanel.linkCameras.addActionListener(e -> link.setSelected(w.explorePanel.linkCameras.isSelected()));
        compare.add(link);
        viewMenu.add(compare);
        bar.add(viewMenu);
        JMenu help = new JMenu("Help");
        help.setMnemonic(KeyEvent.VK_H);
        help.add(item("Keys and mouse", KeyEvent.VK_K, KeyStroke.getKeyStroke(KeyEvent.VK_F1, 0), () -> showKeys(w)));
        JMenuItem about = item("About VolVis", KeyEvent.VK_A, null, () -> showAbout(w));
        about.setName("menu-about");
        help.add(about);
        bar.add(help);
        return bar;
    }

    /** What the view's keys and mouse do, as the README's "The window" says. */
    static final String KEYS = String.join("\n",
            "Left drag: turn     Right or middle drag: pan     Wheel: zoom",
            "R or Home (Ctrl+R anywhere): reset the view",
            modeKeys(),
            "[ and ]: move the slice back and on",
            "Space: play or pause the steps     Page Up, Page Down: the step before, the next",
            "Ctrl+Z, Ctrl+Shift+Z or Ctrl+Y: undo, redo a transfer-function edit",
            "Ctrl+O: open     Ctrl+S: save image     F9: the side panel     Ctrl+W or Ctrl+Q: close");

    /** "1 to 7 (Ctrl+1 to Ctrl+7 anywhere): slicer, MIP, ...": the modes' keys, from the registry. */
    static String modeKeys() {
        java.util.List<RenderMode> keyed = java.util.Arrays.stream(RenderMode.values()).filter(m -> m.key() <= 9).toList();
        int first = keyed.get(0).key();
        int last = keyed.get(keyed.size() - 1).key();
        return first + " to " + last + " (Ctrl+" + first + " to Ctrl+" + last + " anywhere): "
                + String.join(", ", keyed.stream().map(RenderMode::displayName).toList());
    }

    private static void showKeys(MainWindow w) {
        javax.swing.JOptionPane.showMessageDialog(w, KEYS, "Keys and mouse", javax.swing.JOptionPane.INFORMATION_MESSAGE);
    }

    /** The program's name and version, the Java it runs on, and where its documentation is. */
    static String aboutText() {
        return "VolVis " + volvis.Version.NUMBER + ": a volume ray caster for CT, MRI and simulation data\n"
                + "Java " + System.getProperty("java.version") + " (" + System.getProperty("java.vendor") + ")\n"
                + "The README beside the program says what each control does.";
    }

    private static void showAbout(MainWindow w) {
        javax.swing.JOptionPane.showMessageDialog(w, aboutText(), "About VolVis", javax.swing.JOptionPane.INFORMATION_MESSAGE);
    }

    /** A menu listener that runs {@code r} as the menu opens. */
    private static javax.swing.event.MenuListener onOpen(Runnable r) {
        return new javax.swing.event.MenuListener() {
            @Override
            public void menuSelected(javax.swing.event.MenuEvent e) {
                r.run();
            }

            @Override
            public void menuDeselected(javax.swing.event.MenuEvent e) {
            }

            @Override
            public void menuCanceled(javax.swing.event.MenuEvent e) {
            }
        };
    }

    /** The digit key of mode {@code m} (its place in the registry) with {@code modifiers}, or null past 9. */
    static KeyStroke modeKey(RenderMode m, int modifiers) {
        return m.key() <= 9 ? KeyStroke.getKeyStroke(KeyEvent.VK_0 + m.key(), modifiers) : null;
    }

    static JMenuItem item(String text, int mnemonic, KeyStroke key, Runnable action) {
        JMenuItem i = new JMenuItem(text);
        i.setMnemonic(mnemonic);
        i.setAccelerator(key);
        i.addActionListener(e -> action.run());
        return i;
    }

    /**
     * Plain keys in a view: 1, 2, ... switch modes (each mode's {@link RenderMode#key}), R or Home resets the view, Space plays or pauses the
     * steps, Page Up and Page Down step back and on.
     */
    static void installKeys(MainWindow w, VolumeView v) {
        JComponent c = v;
        for (RenderMode m : RenderMode.values()) {
            KeyStroke key = modeKey(m, 0);
            if (key != null) {
                c.getInputMap(JComponent.WHEN_FOCUSED).put(key, "mode-" + m.label());
                c.getActionMap().put("mode-" + m.label(), action(() -> w.setMode(m)));
            }
        }
        c.getInputMap(JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(KeyEvent.VK_R, 0), "reset");
        c.getInputMap(JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(KeyEvent.VK_HOME, 0), "reset");
        c.getActionMap().put("reset", action(w::resetView));
        c.getInputMap(JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(KeyEvent.VK_CLOSE_BRACKET, 0), "slice-on");
        c.getActionMap().put("slice-on", action(() -> w.raycasterPanel.nudgeSlice(1)));
        c.getInputMap(JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(KeyEvent.VK_OPEN_BRACKET, 0), "slice-back");
        c.getActionMap().put("slice-back", action(() -> w.raycasterPanel.nudgeSlice(-1)));
        c.getInputMap(JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(KeyEvent.VK_SPACE, 0), "play");
        c.getActionMap().put("play", action(() -> w.explorePanel.play.doClick()));
        c.getInputMap(JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(KeyEvent.VK_PAGE_DOWN, 0), "next-step");
        c.getActionMap().put("next-step", action(() -> w.explorePanel.next.doClick()));
        c.getInputMap(JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(KeyEvent.VK_PAGE_UP, 0), "previous-step");
        c.getActionMap().put("previous-step", action(() -> w.explorePanel.previous.doClick()));
    }

    private static AbstractAction action(Runnable r) {
        return new AbstractAction() {
            @Override
            public void actionPerformed(ActionEvent e) {
                r.run();
            }
        };
    }
}
