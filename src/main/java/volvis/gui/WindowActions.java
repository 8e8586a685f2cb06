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
        file.add(item("Open...", KeyStroke.getKeyStroke(KeyEvent.VK_O, mod), w::showOpenDialog));
        file.add(w.recentMenu);
        file.add(item("Save image...", KeyStroke.getKeyStroke(KeyEvent.VK_S, mod), w::askSaveImage));
        file.addSeparator();
        file.add(item("Close", KeyStroke.getKeyStroke(KeyEvent.VK_W, mod),
                () -> w.dispatchEvent(new java.awt.event.WindowEvent(w, java.awt.event.WindowEvent.WINDOW_CLOSING))));
        bar.add(file);
        bar.add(UndoKeys.menu(w.tabs, w.tfPanel, w.tf2dPanel));
        JMenu viewMenu = new JMenu("View");
        viewMenu.setMnemonic(KeyEvent.VK_V);
        viewMenu.add(item("Reset view", KeyStroke.getKeyStroke(KeyEvent.VK_R, mod), w::resetView));
        javax.swing.JCheckBoxMenuItem panel = new javax.swing.JCheckBoxMenuItem("Side panel", true);
        panel.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_F9, 0));
        panel.addActionListener(e -> w.setSidePanelVisible(panel.isSelected()));
        viewMenu.add(panel);
        viewMenu.addSeparator();
        for (RenderMode m : RenderMode.values()) {
            viewMenu.add(item(m.displayName(), modeKey(m, mod), () -> w.setMode(m)));
        }
        viewMenu.addSeparator();
        JMenu compare = new JMenu("Compare");
        // one mark, on the layout shown: set as the menu opens, so that the Explore tab's choice shows here too
        javax.swing.ButtonGroup layouts = new javax.swing.ButtonGroup();
        java.util.Map<Integer, javax.swing.JRadioButtonMenuItem> byCount = new java.util.LinkedHashMap<>();
        for (Object[] l : new Object[][] {{1, "Single view"}, {2, "Side by side (1 x 2)"}, {4, "Four panes (2 x 2)"}}) {
            int n = (Integer) l[0];
            javax.swing.JRadioButtonMenuItem it = new javax.swing.JRadioButtonMenuItem((String) l[1]);
            it.addActionListener(e -> w.choosePaneCount(n));
            layouts.add(it);
            byCount.put(n, it);
            compare.add(it);
        }
        compare.addMenuListener(new javax.swing.event.MenuListener() {
            @Override
            public void menuSelected(javax.swing.event.MenuEvent e) {
                javax.swing.JRadioButtonMenuItem shown = byCount.get(w.panes.size());
                if (shown != null) {
                    shown.setSelected(true);
                }
            }

            @Override
            public void menuDeselected(javax.swing.event.MenuEvent e) {
            }

            @Override
            public void menuCanceled(javax.swing.event.MenuEvent e) {
            }
        });
        compare.addSeparator();
        javax.swing.JCheckBoxMenuItem link = new javax.swing.JCheckBoxMenuItem("Link cameras", true);
        link.addActionListener(e -> {
            w.explorePanel.linkCameras.setSelected(link.isSelected());
            w.setLinkCameras(link.isSelected());
        });
        w.explorePanel.linkCameras.addActionListener(e -> link.setSelected(w.explorePanel.linkCameras.isSelected()));
        compare.add(link);
        viewMenu.add(compare);
        bar.add(viewMenu);
        return bar;
    }

    /** The digit key of mode {@code m} (its place in the registry) with {@code modifiers}, or null past 9. */
    static KeyStroke modeKey(RenderMode m, int modifiers) {
        return m.key() <= 9 ? KeyStroke.getKeyStroke(KeyEvent.VK_0 + m.key(), modifiers) : null;
    }

    static JMenuItem item(String text, KeyStroke key, Runnable action) {
        JMenuItem i = new JMenuItem(text);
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
