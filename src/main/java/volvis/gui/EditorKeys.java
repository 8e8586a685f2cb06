package volvis.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.event.ActionEvent;
import java.awt.event.FocusAdapter;
import java.awt.event.FocusEvent;
import javax.swing.AbstractAction;
import javax.swing.JComponent;
import javax.swing.KeyStroke;

/** What the transfer-function editors share for the keyboard: their keys, and the frame that shows they have them. */
final class EditorKeys {
    private static final Color FOCUS = new Color(0x4a, 0x9e, 0xff);

    private EditorKeys() {
    }

    /** The item after {@code selected} of {@code n} (round to the first; the first when none is selected), or −1 for none. */
    static int next(int selected, int n) {
        return n == 0 ? -1 : selected < 0 || selected >= n - 1 ? 0 : selected + 1;
    }

    /** The item before {@code selected} of {@code n} (round to the last; the last when none is selected), or −1 for none. */
    static int previous(int selected, int n) {
        return n == 0 ? -1 : selected <= 0 ? n - 1 : selected - 1;
    }

    /** Key {@code code} with {@code modifiers} runs {@code r} while {@code c} has the focus. */
    static void bind(JComponent c, int code, int modifiers, Runnable r) {
        String name = "volvis-key-" + code + "-" + modifiers;
        c.getInputMap().put(KeyStroke.getKeyStroke(code, modifiers), name);
        c.getActionMap().put(name, new AbstractAction() {
            @Override
            public void actionPerformed(ActionEvent e) {
                r.run();
            }
        });
    }

    /** {@code c} is painted again as it gains or loses the focus, so that its {@link #paintFrame} comes and goes. */
    static void repaintOnFocus(JComponent c) {
        c.addFocusListener(new FocusAdapter() {
            @Override
            public void focusGained(FocusEvent e) {
                c.repaint();
            }

            @Override
            public void focusLost(FocusEvent e) {
                c.repaint();
            }
        });
    }

    /** A blue frame round {@code c} while it has the focus: the keys reach it. */
    static void paintFrame(Graphics2D g, JComponent c) {
        if (c.isFocusOwner()) {
            g.setColor(FOCUS);
            g.setStroke(new BasicStroke(1.5f));
            g.drawRect(1, 1, c.getWidth() - 3, c.getHeight() - 3);
        }
    }
}
