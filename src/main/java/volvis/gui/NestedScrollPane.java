package volvis.gui;

import java.awt.Component;
import java.awt.event.MouseWheelEvent;
import javax.swing.JScrollBar;
import javax.swing.JScrollPane;
import javax.swing.SwingUtilities;

/**
 * A scroll pane inside a scrolled panel (the isosurface list in the Raycaster tab). Swing's scroll pane
 * takes every wheel event that reaches it, even when it has nothing to scroll that way, so a user
 * scrolling the tab stops dead when the list passes under the pointer. Here the wheel scrolls the list
 * while it can move in the wheel's direction and otherwise scrolls the pane around it, as browsers do.
 */
final class NestedScrollPane extends JScrollPane {
    NestedScrollPane(Component view) {
        super(view);
    }

    @Override
    protected void processMouseWheelEvent(MouseWheelEvent e) {
        JScrollPane outer = (JScrollPane) SwingUtilities.getAncestorOfClass(JScrollPane.class, getParent());
        if (outer == null || !isWheelScrollingEnabled() || canScroll(e)) {
            super.processMouseWheelEvent(e);
            return;
        }
        outer.dispatchEvent(SwingUtilities.convertMouseEvent(this, e, outer));
        e.consume();
    }

    /** True if the wheel's turn moves this pane's bar: it shows and is not already at the end it turns towards. */
    private boolean canScroll(MouseWheelEvent e) {
        // as Swing's scroll pane: a shifted wheel, or one without a vertical bar, scrolls sideways
        JScrollBar bar = e.isShiftDown() || !getVerticalScrollBar().isVisible() ? getHorizontalScrollBar() : getVerticalScrollBar();
        if (!bar.isVisible() || e.getPreciseWheelRotation() == 0) {
            return false;
        }
        return e.getPreciseWheelRotation() < 0 ? bar.getValue() > bar.getMinimum()
                : bar.getValue() + bar.getVisibleAmount() < bar.getMaximum();
    }
}
