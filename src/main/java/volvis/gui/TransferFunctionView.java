package volvis.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.RenderingHints;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.geom.Path2D;
import java.util.function.Consumer;
import javax.swing.AbstractAction;
import javax.swing.JColorChooser;
import javax.swing.JComponent;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import volvis.tf.ControlPoint;
import volvis.tf.TFColor;
import volvis.tf.TransferFunction;
import volvis.volume.Histogram;

/**
 * The 1D transfer-function editor: the histogram (log or linear), the control points joined by the
 * opacity curve, a colour bar, and axes: value along x, opacity per unit length along y, the latter
 * zoomable to 0..0.1, 0..0.01 or 0..0.001 (the wheel over the axis) since useful opacities are often
 * small. Click adds a point, drag moves it (kept between its neighbours; an end point that spans the
 * data moves vertically only, {@link #pinned}), right click or Delete removes it, double click picks its
 * colour. A press, drag and release is one step of the function's undo history.
 */
final class TransferFunctionView extends JComponent {
    static final int POINT_RADIUS = 5;
    static final double[] OPACITY_ZOOMS = {1, 0.1, 0.01, 0.001};
    /** How far (pixels) the pointer may wander up or down in a drag before the point's opacity follows it. */
    static final int DRAG_SLOP = 3;
    private static final int BAR_HEIGHT = 14;
    private static final int LEFT = 54;
    private static final int RIGHT = 14;
    /** Above the plot: room for the histogram's scale note. */
    private static final int TOP = 18;
    /** Below the plot: the colour bar, tick labels and the axis title. */
    private static final int BOTTOM = BAR_HEIGHT + 4 + 36;
    /** The narrowest histogram bar, in pixels. */
    static final int BAR_PIXELS = 2;
    private static final Color HISTOGRAM = new Color(0x6a, 0x70, 0x7c);
    private static final Color SPIKE = new Color(0x8c, 0x80, 0x5a);

    /** Hears which point is selected (−1 for none). */
    interface SelectionListener {
        void selected(int index);
    }

    private TransferFunction tf;
    private Histogram histogram;
    private boolean logScale = true;
    private double opacityMax = 1;
    private int selected = -1;
    private SelectionListener selectionListener = i -> { };
    private Consumer<String> readoutListener = s -> { };
    private Runnable zoomListener = () -> { };
    private String xTitle = "value";
    private String yTitle = "opacity per unit length";
    private final TransferFunction.Listener follower = f -> {
        if (selected >= f.size()) {
            selected = -1;
        }
        // the fields show the selected point as it is now, whoever changed it
        selectionListener.selected(selected);
        // and the read-out what lies under a resting pointer now (a point removed, an undo)
        refreshReadout();
        repaint();
    };
    /** Where the pointer rests over the view, or null when it is outside: the read-out follows changes under it. */
    private java.awt.Point pointer;

    TransferFunctionView(ViewerState state) {
        setName("tf-editor");
        setPreferredSize(new Dimension(380, 260));
        setMinimumSize(new Dimension(200, 160));
        setFocusable(true);
        MouseAdapter m = new MouseAdapter() {
            private boolean dragging;
            /** Where the press was, and the grabbed point's opacity then: kept until the pointer moves up or down. */
            private int pressY;
            private double pressOpacity;
            /** Whether the point dragged was {@link #pinned} at the press: an end reaching the data's edge mid-drag still moves. */
            private boolean pressPinned;
            private boolean movedVertically;

            @Override
            public void mousePressed(MouseEvent e) {
                requestFocusInWindow();
                if (tf == null || dragging) {
                    return;
                }
                int hit = pointAt(e.getX(), e.getY());
                if (SwingUtilities.isRightMouseButton(e)) {
                    if (hit >= 0 && deletable(hit)) {
                        select(-1);
                        tf.remove(hit);
                    }
                    return;
                }
                if (!SwingUtilities.isLeftMouseButton(e)) {
                    return;
                }
                if (hit >= 0 && e.getClickCount() == 2) {
                    select(hit);
                    chooseColour();
                    return;
                }
                if (hit < 0 && !plot().contains(e.getX(), e.getY())) {
                    return;
                }
                // adding a point and dragging it on is one step to undo
                tf.history().beginEdit();
                dragging = true;
                if (hit < 0) {
                    double v = valueAt(e.getX());
                    TFColor c = tf.evaluate(v).withAlpha(opacityAt(e.getY()));
                    hit = tf.add(new ControlPoint(v, c));
                }
                select(hit);
                pressY = e.getY();
                pressOpacity = tf.point(hit).color().a();
                pressPinned = pinned(hit);
                movedVertically = false;
                state.setAdjusting(true);
            }

            @Override
            public void mouseDragged(MouseEvent e) {
                if (dragging && selected >= 0) {
                    ControlPoint p = tf.point(selected);
                    double v = pressPinned ? p.value() : valueAt(e.getX());
                    // a sideways drag (and a press's wobble) keeps the opacity: a point above a zoomed axis, drawn on its
                    // top, would otherwise drop to the axis's top
                    movedVertically |= Math.abs(e.getY() - pressY) > DRAG_SLOP;
                    double a = movedVertically ? opacityAt(e.getY()) : pressOpacity;
                    tf.set(selected, new ControlPoint(v, p.color().withAlpha(a)));
                }
                readout(e.getX(), e.getY());
            }

            @Override
            public void mouseReleased(MouseEvent e) {
                if (dragging) {
                    dragging = false;
                    tf.history().endEdit();
                    state.setAdjusting(false);
                }
            }

            @Override
            public void mouseMoved(MouseEvent e) {
                readout(e.getX(), e.getY());
            }

            @Override
            public void mouseExited(MouseEvent e) {
                pointer = null;
                readoutListener.accept(" ");
            }

            @Override
            public void mouseWheelMoved(MouseWheelEvent e) {
                if (e.getX() < plot().x || (e.getWheelRotation() != 0 && e.isControlDown())) {
                    zoomBy(e.getWheelRotation());
                }
            }
        };
        addMouseListener(m);
        addMouseMotionListener(m);
        addMouseWheelListener(m);
        getInputMap().put(KeyStroke.getKeyStroke(KeyEvent.VK_DELETE, 0), "delete-point");
        getInputMap().put(KeyStroke.getKeyStroke(KeyEvent.VK_BACK_SPACE, 0), "delete-point");
        getActionMap().put("delete-point", new AbstractAction() {
            @Override
            public void actionPerformed(java.awt.event.ActionEvent e) {
                deleteSelected();
            }
        });
        // the keyboard: Left and Right select the point before or after, Up and Down raise or lower its opacity (by a
        // hundredth, a tenth with Shift), Shift+Left and Shift+Right move it by a hundredth of the range, Insert adds a
        // point after it; each change one step to undo. The focus shows as a frame.
        EditorKeys.bind(this, KeyEvent.VK_LEFT, 0, () -> select(EditorKeys.previous(selected, tf != null ? tf.size() : 0)));
        EditorKeys.bind(this, KeyEvent.VK_RIGHT, 0, () -> select(EditorKeys.next(selected, tf != null ? tf.size() : 0)));
        EditorKeys.bind(this, KeyEvent.VK_UP, 0, () -> nudgeOpacity(0.01));
        EditorKeys.bind(this, KeyEvent.VK_DOWN, 0, () -> nudgeOpacity(-0.01));
        EditorKeys.bind(this, KeyEvent.VK_UP, java.awt.event.InputEvent.SHIFT_DOWN_MASK, () -> nudgeOpacity(0.1));
        EditorKeys.bind(this, KeyEvent.VK_DOWN, java.awt.event.InputEvent.SHIFT_DOWN_MASK, () -> nudgeOpacity(-0.1));
        EditorKeys.bind(this, KeyEvent.VK_LEFT, java.awt.event.InputEvent.SHIFT_DOWN_MASK, () -> nudgeValue(-0.01));
        EditorKeys.bind(this, KeyEvent.VK_RIGHT, java.awt.event.InputEvent.SHIFT_DOWN_MASK, () -> nudgeValue(0.01));
        EditorKeys.bind(this, KeyEvent.VK_INSERT, 0, this::insertAfterSelected);
        EditorKeys.repaintOnFocus(this);
    }

    /** Raises the selected point's opacity by {@code d} (lowers it for d < 0), within [0, 1]. */
    void nudgeOpacity(double d) {
        if (tf == null || selected < 0 || selected >= tf.size()) {
            return;
        }
        ControlPoint p = tf.point(selected);
        tf.set(selected, new ControlPoint(p.value(), p.color().withAlpha(Math.max(0, Math.min(1, p.color().a() + d)))));
    }

    /** Moves the selected point by {@code share} of the plot's range, short of its neighbours; an end pinned to the data stays. */
    void nudgeValue(double share) {
        if (tf == null || selected < 0 || selected >= tf.size() || pinned(selected)) {
            return;
        }
        ControlPoint p = tf.point(selected);
        double step = share * (hi() - lo());
        double below = selected > 0 ? tf.point(selected - 1).value() : Double.NEGATIVE_INFINITY;
        double above = selected < tf.size() - 1 ? tf.point(selected + 1).value() : Double.POSITIVE_INFINITY;
        // short of a neighbour by a thousandth of the range, so that points keep their order; never the other way (a
        // point already nearer its neighbour than that stays)
        double gap = 1e-3 * (hi() - lo());
        double v = step < 0 ? Math.max(p.value() + step, Math.min(p.value(), below + gap))
                : Math.min(p.value() + step, Math.max(p.value(), above - gap));
        if (v > below && v < above) {
            tf.set(selected, new ControlPoint(v, p.color()));
        }
    }

    /** Adds a point halfway to the next (after the last: halfway to the range's end; none selected: the middle), selected. */
    void insertAfterSelected() {
        if (tf == null) {
            return;
        }
        int i = selected >= 0 && selected < tf.size() ? selected : -1;
        double v;
        if (i < 0) {
            v = 0.5 * (lo() + hi());
        } else if (i < tf.size() - 1) {
            v = 0.5 * (tf.point(i).value() + tf.point(i + 1).value());
        } else {
            v = 0.5 * (tf.point(i).value() + hi());
        }
        if (i >= 0 && !(v > tf.point(i).value()) && i > 0) {
            // the last point at the range's end: no room after it, so halfway to the one before
            v = 0.5 * (tf.point(i - 1).value() + tf.point(i).value());
        }
        for (int k = 0; k < tf.size(); k++) {
            if (tf.point(k).value() == v) {
                // no room between the two (or at the middle): no point on top of another
                return;
            }
        }
        select(tf.add(new ControlPoint(v, tf.evaluate(v))));
    }

    void setSelectionListener(SelectionListener l) {
        selectionListener = l;
    }

    /** Hears the read-out of what lies under the cursor: value, histogram count, opacity. */
    void setReadoutListener(Consumer<String> l) {
        readoutListener = l;
    }

    void setZoomListener(Runnable l) {
        zoomListener = l;
    }

    /**
     * Shows {@code f} over {@code h}; the axis titles name the field and the unit length of the
     * opacities; the opacity axis zooms to hold the function's largest opacity.
     */
    void bind(TransferFunction f, Histogram h, String field, String unit) {
        histogram = h;
        xTitle = field != null && !field.isBlank() ? "value of " + field : "value";
        yTitle = "opacity per " + unit;
        if (f == tf) {
            // another step of the same field (steps playing): the user's selection, drag and zoom go on
            refreshReadout();
            repaint();
            return;
        }
        if (tf != null) {
            tf.removeListener(follower);
        }
        tf = f;
        tf.addListener(follower);
        double top = 0;
        for (ControlPoint p : f.points()) {
            top = Math.max(top, p.color().a());
        }
        double zoom = 1;
        for (double z : OPACITY_ZOOMS) {
            if (top <= z) {
                zoom = z;
            }
        }
        opacityMax = zoom;
        zoomListener.run();
        select(-1);
        refreshReadout();
        repaint();
    }

    TransferFunction transferFunction() {
        return tf;
    }

    void setLogScale(boolean on) {
        logScale = on;
        repaint();
    }

    boolean isLogScale() {
        return logScale;
    }

    /** The top of the opacity axis: 1, 0.1, 0.01 or 0.001. */
    double opacityMax() {
        return opacityMax;
    }

    void setOpacityMax(double max) {
        if (max > 0 && max <= 1 && max != opacityMax) {
            opacityMax = max;
            zoomListener.run();
            repaint();
        }
    }

    /** Zooms the opacity axis in (negative) or out (positive) by steps of ten. */
    void zoomBy(int steps) {
        int i = 0;
        while (i < OPACITY_ZOOMS.length - 1 && OPACITY_ZOOMS[i] > opacityMax) {
            i++;
        }
        setOpacityMax(OPACITY_ZOOMS[Math.max(0, Math.min(OPACITY_ZOOMS.length - 1, i - steps))]);
    }

    int selected() {
        return selected;
    }

    void select(int i) {
        selected = tf != null && i < tf.size() ? i : -1;
        selectionListener.selected(selected);
        repaint();
    }

    /**
     * Whether point {@code i} is an end that spans the data: the first at or below the histogram's minimum, the last
     * at or above its maximum (either, without a histogram). It keeps its value and is not deleted, so that the
     * function covers the data. An end inside the data's range (a preset of absolute values, or a point added
     * beyond an end) moves and is deleted as any other point.
     */
    boolean pinned(int i) {
        if (tf == null || i < 0 || i >= tf.size()) {
            return false;
        }
        int last = tf.size() - 1;
        double v = tf.point(i).value();
        return (i == 0 && (histogram == null || v <= histogram.min())) || (i == last && (histogram == null || v >= histogram.max()));
    }

    /** Whether point {@code i} may be deleted: it is not {@link #pinned} and two points stay. */
    boolean deletable(int i) {
        return tf != null && i >= 0 && i < tf.size() && tf.size() > 2 && !pinned(i);
    }

    void deleteSelected() {
        if (deletable(selected)) {
            int i = selected;
            select(-1);
            tf.remove(i);
        }
    }

    void chooseColour() {
        if (selected < 0) {
            return;
        }
        ControlPoint p = tf.point(selected);
        TFColor c = p.color();
        Color chosen = JColorChooser.showDialog(this, "Colour of the control point",
                new Color((float) c.r(), (float) c.g(), (float) c.b()));
        if (chosen != null && selected >= 0) {
            float[] rgb = chosen.getRGBColorComponents(null);
            tf.set(selected, new ControlPoint(p.value(), c.withRgb(rgb[0], rgb[1], rgb[2])));
        }
    }

    /** The plot area, in component coordinates. */
    Rectangle plot() {
        return new Rectangle(LEFT, TOP, Math.max(1, getWidth() - LEFT - RIGHT), Math.max(1, getHeight() - TOP - BOTTOM));
    }

    private double lo() {
        double h = histogram != null ? histogram.min() : tf.point(0).value();
        return Math.min(h, tf.point(0).value());
    }

    private double hi() {
        double h = histogram != null ? histogram.max() : tf.point(tf.size() - 1).value();
        double v = Math.max(h, tf.point(tf.size() - 1).value());
        return v > lo() ? v : lo() + 1;
    }

    int xOf(double value) {
        Rectangle p = plot();
        return p.x + (int) Math.round((value - lo()) / (hi() - lo()) * p.width);
    }

    /** The height of {@code opacity}; opacities above the zoomed axis sit on its top. */
    int yOf(double opacity) {
        Rectangle p = plot();
        return p.y + (int) Math.round((1 - Math.min(1, opacity / opacityMax)) * p.height);
    }

    double valueAt(int x) {
        Rectangle p = plot();
        double t = Math.max(0, Math.min(1, (x - p.x) / (double) p.width));
        return lo() + t * (hi() - lo());
    }

    double opacityAt(int y) {
        Rectangle p = plot();
        return opacityMax * Math.max(0, Math.min(1, 1 - (y - p.y) / (double) p.height));
    }

    /** The histogram bars for the plot's width as drawn, or null without a histogram. */
    HistogramBars bars() {
        if (histogram == null || histogram.total() == 0) {
            return null;
        }
        double across = (histogram.max() - histogram.min()) / (hi() - lo()) * plot().width;
        return HistogramBars.of(histogram, Math.max(1, across), BAR_PIXELS);
    }

    /** What the histogram's scale says on screen (empty for the log scale without clipping). */
    String histogramNote() {
        HistogramBars b = bars();
        if (b == null || logScale) {
            return logScale ? "log" : "";
        }
        return b.clipped ? "linear · spikes clipped" : "linear";
    }

    /** "value 1234 · 56 voxels · opacity 0.02" for the cursor at (x, y). */
    String readoutAt(int x, int y) {
        if (tf == null) {
            return " ";
        }
        double v = valueAt(x);
        StringBuilder s = new StringBuilder("value ").append(NumberSpinner.format(v));
        HistogramBars b = bars();
        if (b != null) {
            int i = b.barAt(v);
            s.append("  ·  ").append(i >= 0 ? b.counts[i] : 0).append(" voxels");
        }
        s.append("  ·  opacity ").append(NumberSpinner.format(tf.evaluate(v).a()));
        if (plot().contains(x, y)) {
            s.append(" (cursor ").append(Axes.label(opacityAt(y), opacityMax / 1000)).append(')');
        }
        return s.toString();
    }

    private void readout(int x, int y) {
        pointer = new java.awt.Point(x, y);
        readoutListener.accept(readoutAt(x, y));
    }

    /** The read-out again for the resting pointer, if any: the function or the histogram under it changed. */
    private void refreshReadout() {
        java.awt.Point p = pointer;
        if (p != null) {
            readout(p.x, p.y);
        }
    }

    private int pointAt(int x, int y) {
        int best = -1;
        double bestD = (POINT_RADIUS + 3) * (POINT_RADIUS + 3);
        for (int i = 0; i < tf.size(); i++) {
            ControlPoint p = tf.point(i);
            double dx = xOf(p.value()) - x;
            double dy = yOf(p.color().a()) - y;
            double d = dx * dx + dy * dy;
            if (d <= bestD) {
                bestD = d;
                best = i;
            }
        }
        return best;
    }

    @Override
    protected void paintComponent(Graphics g0) {
        Graphics2D g = (Graphics2D) g0.create();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setFont(getFont().deriveFont(Font.PLAIN, 11f));
        g.setColor(new Color(0x20, 0x22, 0x26));
        g.fillRect(0, 0, getWidth(), getHeight());
        if (tf == null) {
            g.dispose();
            return;
        }
        Rectangle p = plot();
        g.setColor(new Color(0x2c, 0x2f, 0x35));
        g.fillRect(p.x, p.y, p.width, p.height);
        HistogramBars bars = bars();
        Rectangle unclipped = g.getClipBounds();
        g.clipRect(p.x, p.y, p.width + 1, p.height);
        if (bars != null) {
            for (int b = 0; b < bars.size(); b++) {
                double h = bars.height(b, logScale);
                if (h <= 0) {
                    continue;
                }
                int x0 = xOf(bars.start(b));
                int x1 = Math.max(x0 + 1, xOf(bars.start(b + 1)));
                int hh = Math.max(1, (int) Math.round(h * p.height));
                boolean cut = !logScale && bars.spike[b] && bars.counts[b] > bars.linearTop;
                g.setColor(cut ? SPIKE : HISTOGRAM);
                g.fillRect(x0, p.y + p.height - hh, x1 - x0, hh);
                if (cut) {
                    // a clipped spike: a notch at its top says it goes on
                    g.setColor(new Color(0x20, 0x22, 0x26));
                    g.fillRect(x0, p.y + 3, x1 - x0, 2);
                }
            }
        }
        g.setClip(unclipped);
        // light grid at the opacity ticks
        double step = Axes.step(0, opacityMax, Math.max(2, p.height / 40));
        g.setColor(new Color(0x3a, 0x3e, 0x46));
        for (double a = step; a < opacityMax - step * 1e-6; a += step) {
            g.drawLine(p.x, yOf(a), p.x + p.width, yOf(a));
        }
        // colour bar: colour over a checker-free dark ground, weighted by opacity
        int barY = p.y + p.height + 4;
        for (int x = p.x; x < p.x + p.width; x++) {
            TFColor c = tf.evaluate(valueAt(x));
            g.setColor(new Color((float) c.r(), (float) c.g(), (float) c.b()));
            g.drawLine(x, barY, x, barY + BAR_HEIGHT / 2);
            float a = (float) Math.min(1, c.a() / opacityMax);
            g.setColor(new Color((float) c.r() * a, (float) c.g() * a, (float) c.b() * a));
            g.drawLine(x, barY + BAR_HEIGHT / 2, x, barY + BAR_HEIGHT);
        }
        Axes.drawHorizontal(g, p, barY + BAR_HEIGHT, lo(), hi(), this::xOf, xTitle);
        Axes.drawVertical(g, p, 0, opacityMax, a -> yOf(a), yTitle);
        String note = histogramNote();
        FontMetrics fm = g.getFontMetrics();
        int nw = fm.stringWidth(note);
        g.setColor(Axes.TEXT);
        g.drawString("histogram: " + note, p.x + p.width - nw - fm.stringWidth("histogram: "), p.y - 5);

        Rectangle clip = g.getClipBounds();
        g.clipRect(p.x - POINT_RADIUS - 2, p.y - POINT_RADIUS - 2, p.width + 2 * POINT_RADIUS + 4, p.height + 2 * POINT_RADIUS + 4);
        Path2D curve = new Path2D.Double();
        for (int i = 0; i < tf.size(); i++) {
            ControlPoint cp = tf.point(i);
            if (i == 0) {
                curve.moveTo(xOf(cp.value()), yOf(cp.color().a()));
            } else {
                curve.lineTo(xOf(cp.value()), yOf(cp.color().a()));
            }
        }
        g.setStroke(new BasicStroke(1.6f));
        g.setColor(new Color(0xf0, 0xf0, 0xf0));
        g.draw(curve);
        for (int i = 0; i < tf.size(); i++) {
            ControlPoint cp = tf.point(i);
            int x = xOf(cp.value());
            int y = yOf(cp.color().a());
            g.setColor(new Color((float) cp.color().r(), (float) cp.color().g(), (float) cp.color().b()));
            g.fillOval(x - POINT_RADIUS, y - POINT_RADIUS, 2 * POINT_RADIUS, 2 * POINT_RADIUS);
            g.setColor(i == selected ? Color.YELLOW : Color.WHITE);
            g.setStroke(new BasicStroke(i == selected ? 2.5f : 1.2f));
            g.drawOval(x - POINT_RADIUS, y - POINT_RADIUS, 2 * POINT_RADIUS, 2 * POINT_RADIUS);
            if (cp.color().a() > opacityMax) {
                // above the zoomed axis: an arrow says the point lies higher
                g.fillPolygon(new int[] {x - 4, x + 4, x}, new int[] {y + POINT_RADIUS + 6, y + POINT_RADIUS + 6, y + POINT_RADIUS + 1}, 3);
            }
        }
        g.setClip(clip);
        EditorKeys.paintFrame(g, this);
        g.dispose();
    }

}
