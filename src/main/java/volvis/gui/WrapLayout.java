package volvis.gui;

import java.awt.Component;
import java.awt.Container;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.Insets;

/**
 * A left-aligned flow of controls that wraps onto more lines when its panel is narrow, and asks for
 * the height of those lines, so that nothing is cut off whatever width the side panel gets. The
 * width comes from {@code widthSource} (the tab the row lives in), whose size is set before the
 * rows are laid out, rather than from the row's own width of the previous layout.
 */
final class WrapLayout extends FlowLayout {
    private final Container widthSource;

    WrapLayout(Container widthSource) {
        super(FlowLayout.LEFT, 4, 1);
        this.widthSource = widthSource;
    }

    @Override
    public Dimension preferredLayoutSize(Container target) {
        return size(target, true);
    }

    @Override
    public Dimension minimumLayoutSize(Container target) {
        Dimension d = size(target, false);
        d.width = Math.min(d.width, 120);
        return d;
    }

    private Dimension size(Container target, boolean preferred) {
        synchronized (target.getTreeLock()) {
            Insets source = widthSource.getInsets();
            int available = widthSource.getWidth() - source.left - source.right;
            if (available <= 0) {
                available = target.getWidth() > 0 ? target.getWidth() : Integer.MAX_VALUE;
            }
            Insets in = target.getInsets();
            int max = available - in.left - in.right - 2 * getHgap();
            int width = 0;
            int height = 0;
            int rowWidth = 0;
            int rowHeight = 0;
            for (Component c : target.getComponents()) {
                if (!c.isVisible()) {
                    continue;
                }
                Dimension d = preferred ? c.getPreferredSize() : c.getMinimumSize();
                if (rowWidth > 0 && rowWidth + getHgap() + d.width > max) {
                    width = Math.max(width, rowWidth);
                    height += rowHeight + getVgap();
                    rowWidth = 0;
                    rowHeight = 0;
                }
                rowWidth += (rowWidth > 0 ? getHgap() : 0) + d.width;
                rowHeight = Math.max(rowHeight, d.height);
            }
            width = Math.max(width, rowWidth);
            height += rowHeight;
            return new Dimension(width + in.left + in.right + 2 * getHgap(), height + in.top + in.bottom + 2 * getVgap());
        }
    }
}
