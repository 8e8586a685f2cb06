package volvis.gui;

import java.awt.Toolkit;
import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import javax.swing.AbstractAction;
import javax.swing.JComponent;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.JTabbedPane;
import javax.swing.KeyStroke;

/**
 * Undo and redo of the transfer functions: Ctrl+Z and Ctrl+Shift+Z (also Ctrl+Y) inside an editor's
 * tab, and an Edit menu for the window that undoes the editor shown, or else the one edited last.
 */
final class UndoKeys {
    static final KeyStroke UNDO = KeyStroke.getKeyStroke(KeyEvent.VK_Z, menuMask());
    static final KeyStroke REDO = KeyStroke.getKeyStroke(KeyEvent.VK_Z, menuMask() | InputEvent.SHIFT_DOWN_MASK);
    static final KeyStroke REDO_Y = KeyStroke.getKeyStroke(KeyEvent.VK_Y, menuMask());

    private UndoKeys() {
    }

    private static int menuMask() {
        try {
            return Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx();
        } catch (java.awt.HeadlessException e) {
            return InputEvent.CTRL_DOWN_MASK;
        }
    }

    /**
     * An editor's Undo and Redo buttons, each enabled only when the history of the function shown ({@code history}, null
     * when none is) has an edit to undo or redo. The editor calls {@link #show} on each change of its state; a drag in
     * {@code view} becomes a step once it ends (EditHistory.endEdit, on the view's release), with no change of the
     * function, so the release shows them too.
     */
    static final class Buttons {
        final javax.swing.JButton undo = new javax.swing.JButton("Undo");
        final javax.swing.JButton redo = new javax.swing.JButton("Redo");
        private final java.util.function.Supplier<volvis.tf.EditHistory<?>> history;

        Buttons(String prefix, java.util.function.Supplier<volvis.tf.EditHistory<?>> history, Runnable onUndo, Runnable onRedo,
                JComponent view) {
            this.history = history;
            undo.setName(prefix + "-undo");
            undo.addActionListener(e -> onUndo.run());
            redo.setName(prefix + "-redo");
            redo.addActionListener(e -> onRedo.run());
            view.addMouseListener(new java.awt.event.MouseAdapter() {
                @Override
                public void mouseReleased(java.awt.event.MouseEvent e) {
                    javax.swing.SwingUtilities.invokeLater(Buttons.this::show);
                }
            });
            show();
        }

        /** Enables each button as the history shown now allows. */
        void show() {
            undo.setEnabled(can(true));
            redo.setEnabled(can(false));
        }

        /** Whether the function shown has an edit to undo (true) or redo (false): the Edit menu's items follow it. */
        boolean can(boolean back) {
            volvis.tf.EditHistory<?> h = history.get();
            return h != null && (back ? h.canUndo() : h.canRedo());
        }
    }

    /** Binds the keys anywhere inside {@code c} (its fields included). */
    static void install(JComponent c, Runnable undo, Runnable redo) {
        c.getInputMap(JComponent.WHEN_ANCESTOR_OF_FOCUSED_COMPONENT).put(UNDO, "tf-undo");
        c.getInputMap(JComponent.WHEN_ANCESTOR_OF_FOCUSED_COMPONENT).put(REDO, "tf-redo");
        c.getInputMap(JComponent.WHEN_ANCESTOR_OF_FOCUSED_COMPONENT).put(REDO_Y, "tf-redo");
        c.getActionMap().put("tf-undo", action(undo));
        c.getActionMap().put("tf-redo", action(redo));
    }

    private static AbstractAction action(Runnable r) {
        return new AbstractAction() {
            @Override
            public void actionPerformed(ActionEvent e) {
                r.run();
            }
        };
    }

    /** The window's Edit menu: Undo and Redo of the transfer function in the tab shown, else the last edited. */
    static JMenu menu(JTabbedPane tabs, TransferFunctionPanel oneD, TransferFunction2DPanel twoD) {
        JMenu edit = new JMenu("Edit");
        edit.setMnemonic(KeyEvent.VK_E);
        JMenuItem undo = new JMenuItem("Undo transfer-function edit");
        undo.setName("menu-undo");
        undo.setMnemonic(KeyEvent.VK_U);
        undo.setAccelerator(UNDO);
        undo.addActionListener(e -> {
            if (target(tabs, oneD, twoD) == oneD) {
                oneD.undo();
            } else {
                twoD.undo();
            }
        });
        JMenuItem redo = new JMenuItem("Redo transfer-function edit");
        redo.setName("menu-redo");
        redo.setMnemonic(KeyEvent.VK_R);
        redo.setAccelerator(REDO);
        Runnable redoShown = () -> {
            if (target(tabs, oneD, twoD) == oneD) {
                oneD.redo();
            } else {
                twoD.redo();
            }
        };
        redo.addActionListener(e -> redoShown.run());
        // an item has one accelerator: Ctrl+Y, the other redo key, reaches the same action from anywhere in the window
        // (the view, the other tabs), as Ctrl+Shift+Z does; inside an editor its own binding (install) comes first
        edit.getInputMap(JComponent.WHEN_IN_FOCUSED_WINDOW).put(REDO_Y, "tf-redo");
        edit.getActionMap().put("tf-redo", action(redoShown));
        edit.add(undo);
        edit.add(redo);
        // shown enabled only where there is an edit to undo or redo; closed, both stay enabled, so that their keys reach
        // the handlers above, which do nothing when there is none
        edit.addMenuListener(new javax.swing.event.MenuListener() {
            @Override
            public void menuSelected(javax.swing.event.MenuEvent e) {
                boolean one = target(tabs, oneD, twoD) == oneD;
                Buttons b = one ? oneD.undoButtons : twoD.undoButtons;
                undo.setEnabled(b.can(true));
                redo.setEnabled(b.can(false));
            }

            @Override
            public void menuDeselected(javax.swing.event.MenuEvent e) {
                undo.setEnabled(true);
                redo.setEnabled(true);
            }

            @Override
            public void menuCanceled(javax.swing.event.MenuEvent e) {
                menuDeselected(e);
            }
        });
        return edit;
    }

    private static Object target(JTabbedPane tabs, TransferFunctionPanel oneD, TransferFunction2DPanel twoD) {
        java.awt.Component shown = tabs.getSelectedComponent();
        if (shown == oneD || shown == twoD) {
            return shown;
        }
        return twoD.lastEdit() > oneD.lastEdit() ? twoD : oneD;
    }
}
