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
        redo.setAccelerator(REDO);
        redo.addActionListener(e -> {
            if (target(tabs, oneD, twoD) == oneD) {
                oneD.redo();
            } else {
                twoD.redo();
            }
        });
        edit.add(undo);
        edit.add(redo);
        // shown enabled only where there is an edit to undo or redo; closed, both stay enabled, so that their keys reach
        // the handlers above, which do nothing when there is none
        edit.addMenuListener(new javax.swing.event.MenuListener() {
            @Override
            public void menuSelected(javax.swing.event.MenuEvent e) {
                boolean one = target(tabs, oneD, twoD) == oneD;
                undo.setEnabled(one ? oneD.canStep(true) : twoD.canStep(true));
                redo.setEnabled(one ? oneD.canStep(false) : twoD.canStep(false));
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
