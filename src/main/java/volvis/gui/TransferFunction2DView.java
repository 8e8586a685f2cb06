package volvis.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Polygon;
import java.awt.Rectangle;
import java.awt.RenderingHints;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import javax.swing.JComponent;
import volvis.tf.TransferFunction2D;
import volvis.tf.TriangleWidget;
import volvis.volume.JointHistogram;

/**
 * The 2D transfer-function editor: the intensity x gradient-magnitude histogram (log scale), and over
 * it each of Levoy's triangle widgets, its apex at the base intensity on the |∇f| = 0 axis and its top
 * edge at ± radius x the largest magnitude, with axes of value (x) and gradient magnitude (y). Drag the
 * base to move the intensity, a top corner to change the radius; click inside a widget to select it.
 * One drag is one step of the function's undo history.
 */
final class TransferFunction2DView extends JComponent {
    private static final int LEFT = 54;
    private static final int RIGHT = 14;
    private static final int TOP = 10;
    private static final int BOTTOM = 38;
    static final int HANDLE = 6;

    interface SelectionListener {
        void selected(int index);
    }

    private enum Grab { NONE, BASE, RADIUS }


    private TransferFunction2D tf;
    private JointHistogram histogram;
    private BufferedImage backdrop;
    private int selected = -1;
    private SelectionListener selectionListener = i -> { };
    private java.util.function.Consumer<String> readoutListener = s -> { };
    private String xTitle = "value";
    private String yTitle = "gradient magnitude |∇f|";
    private final TransferFunction2D.Listener follower = f -> {
        if (selected >= f.size()) {
            selected = -1;
        }
        selectionListener.selected(selected);
        repaint();
    };

    TransferFunction2DView(ViewerState state) {
        setName("tf2d-editor");
        setPreferredSize(new Dimension(380, 300));
        MouseAdapter m = new MouseAdapter() {
            private Grab grab = Grab.NONE;
            /** Where in a grabbed widget the press was, as a value from its base: a drag moves the widget by the pointer's motion. */
            private double grabOffset;

            @Override
            public void mousePressed(MouseEvent e) {
                // no histogram yet (its gradient is computed, or could not be): nothing is drawn, so nothing to grab
                if (tf == null || histogram == null) {
                    return;
                }
                grab = Grab.NONE;
                for (int i = tf.size() - 1; i >= 0 && grab == Grab.NONE; i--) {
                    TriangleWidget w = tf.widget(i);
                    if (near(e.getX(), e.getY(), xOf(w.baseIntensity()), bottom())) {
                        select(i);
                        grab = Grab.BASE;
                    } else if (near(e.getX(), e.getY(), cornerHandle(w, 1), top()) || near(e.getX(), e.getY(), cornerHandle(w, -1), top())) {
                        select(i);
                        grab = Grab.RADIUS;
                    }
                }
                if (grab == Grab.NONE) {
                    for (int i = tf.size() - 1; i >= 0; i--) {
                        if (triangle(tf.widget(i)).contains(e.getX(), e.getY())) {
                            select(i);
                            grab = Grab.BASE;
                            break;
                        }
                    }
                }
                if (grab != Grab.NONE) {
                    TriangleWidget g = tf.widget(selected);
                    Rectangle p = plot();
                    int baseX = xOf(g.baseIntensity());
                    // a corner follows the pointer (the handle clamped at the edge too: the corner comes to it), unless
                    // the base is off the plot: then the pointer's distance from the base says nothing of the corner
                    // under it, and the radius follows the pointer's motion from the press instead
                    boolean baseOff = baseX < p.x || baseX > p.x + p.width;
                    grabOffset = grab == Grab.BASE ? valueAt(e.getX()) - g.baseIntensity()
                            : baseOff ? Math.abs(valueAt(e.getX()) - g.baseIntensity()) - g.radius() * maxGradient() : 0;
                    // one drag is one step to undo
                    tf.history().beginEdit();
                    state.setAdjusting(true);
                }
            }

            @Override
            public void mouseMoved(MouseEvent e) {
                readoutListener.accept(readoutAt(e.getX(), e.getY()));
            }

            @Override
            public void mouseExited(MouseEvent e) {
                readoutListener.accept(" ");
            }

            @Override
            public void mouseDragged(MouseEvent e) {
                readoutListener.accept(readoutAt(e.getX(), e.getY()));
                if (grab == Grab.NONE || selected < 0 || histogram == null) {
                    return;
                }
                TriangleWidget w = tf.widget(selected);
                if (grab == Grab.BASE) {
                    tf.set(selected, w.withBase(valueAt(e.getX()) - grabOffset));
                } else {
                    // a corner dragged onto the base keeps the thinnest band a pixel shows, never radius 0
                    double pixel = Math.abs(valueAt(1) - valueAt(0)) / maxGradient();
                    double r = Math.max(pixel, (Math.abs(valueAt(e.getX()) - w.baseIntensity()) - grabOffset) / maxGradient());
                    if (r > 0 && Double.isFinite(r)) {
                        tf.set(selected, w.withRadius(r));
                    }
                }
            }

            @Override
            public void mouseReleased(MouseEvent e) {
                if (grab != Grab.NONE) {
                    grab = Grab.NONE;
                    tf.history().endEdit();
                    state.setAdjusting(false);
                }
            }
        };
        addMouseListener(m);
        addMouseMotionListener(m);
        // the keyboard, as the 1D editor's: Left and Right select the widget before or after, Shift+Left and Shift+Right
        // move its base by a hundredth of the value range, Up and Down change its opacity by 0.01 (0.1 with Shift),
        // Page Up and Page Down widen or narrow it by a tenth; each change one step to undo. The focus shows as a frame.
        setFocusable(true);
        addMouseListener(new java.awt.event.MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                requestFocusInWindow();
            }
        });
        int shift = java.awt.event.InputEvent.SHIFT_DOWN_MASK;
        EditorKeys.bind(this, java.awt.event.KeyEvent.VK_LEFT, 0, () -> select(EditorKeys.previous(selected, tf != null ? tf.size() : 0)));
        EditorKeys.bind(this, java.awt.event.KeyEvent.VK_RIGHT, 0, () -> select(EditorKeys.next(selected, tf != null ? tf.size() : 0)));
        EditorKeys.bind(this, java.awt.event.KeyEvent.VK_LEFT, shift, () -> nudge(w -> w.withBase(inRange(w.baseIntensity() - 0.01 * valueRange()))));
        EditorKeys.bind(this, java.awt.event.KeyEvent.VK_RIGHT, shift, () -> nudge(w -> w.withBase(inRange(w.baseIntensity() + 0.01 * valueRange()))));
        EditorKeys.bind(this, java.awt.event.KeyEvent.VK_UP, 0, () -> nudge(w -> w.withOpacity(Math.min(1, w.opacity() + 0.01))));
        EditorKeys.bind(this, java.awt.event.KeyEvent.VK_DOWN, 0, () -> nudge(w -> w.withOpacity(Math.max(0, w.opacity() - 0.01))));
        EditorKeys.bind(this, java.awt.event.KeyEvent.VK_UP, shift, () -> nudge(w -> w.withOpacity(Math.min(1, w.opacity() + 0.1))));
        EditorKeys.bind(this, java.awt.event.KeyEvent.VK_DOWN, shift, () -> nudge(w -> w.withOpacity(Math.max(0, w.opacity() - 0.1))));
        EditorKeys.bind(this, java.awt.event.KeyEvent.VK_PAGE_UP, 0, () -> nudge(w -> w.withRadius(w.radius() * 1.1)));
        EditorKeys.bind(this, java.awt.event.KeyEvent.VK_PAGE_DOWN, 0, () -> nudge(w -> w.withRadius(w.radius() / 1.1)));
        EditorKeys.repaintOnFocus(this);
    }

    /** {@code v} within the data's values, where the panel's field takes a base (as it is, before there is a histogram). */
    private double inRange(double v) {
        return histogram != null ? Math.max(histogram.minValue(), Math.min(histogram.maxValue(), v)) : v;
    }

    /** The value axis's span (1 before there is a histogram). */
    private double valueRange() {
        return histogram != null && histogram.maxValue() > histogram.minValue() ? histogram.maxValue() - histogram.minValue() : 1;
    }

    /** The selected widget changed by {@code change}, one step to undo (none if it stays the same); nothing without one. */
    void nudge(java.util.function.UnaryOperator<TriangleWidget> change) {
        if (tf == null || selected < 0 || selected >= tf.size()) {
            return;
        }
        tf.set(selected, change.apply(tf.widget(selected)));
    }

    void setSelectionListener(SelectionListener l) {
        selectionListener = l;
    }

    void setReadoutListener(java.util.function.Consumer<String> l) {
        readoutListener = l;
    }

    /** Shows {@code f} over {@code h}; the axis titles name the field. */
    void bind(TransferFunction2D f, JointHistogram h, String field) {
        if (h != histogram) {
            backdrop = h != null ? image(h) : null;
        }
        histogram = h;
        xTitle = field != null && !field.isBlank() ? "value of " + field : "value";
        yTitle = "|∇f| (value per world unit)";
        if (f == tf) {
            // another step of the same field, or its gradient's arrival: the selected widget and a drag go on (the
            // first widget is selected once there is one, as for a new function)
            if (selected < 0 || selected >= f.size()) {
                select(f.size() > 0 ? 0 : -1);
            }
            repaint();
            return;
        }
        if (tf != null) {
            tf.removeListener(follower);
        }
        tf = f;
        tf.addListener(follower);
        select(f.size() > 0 ? 0 : -1);
        repaint();
    }

    private String waitingText = "Computing the gradient for the 2D histogram...";

    /** What the editor shows while it has no histogram (the gradient is on its way, or failed). */
    void setWaitingText(String text) {
        waitingText = text;
        repaint();
    }

    /** The histogram shown, or null while there is none. */
    JointHistogram histogram() {
        return histogram;
    }

    int selected() {
        return selected;
    }

    TransferFunction2D transferFunction() {
        return tf;
    }

    void select(int i) {
        selected = tf != null && i < tf.size() ? i : -1;
        selectionListener.selected(selected);
        repaint();
    }

    private static BufferedImage image(JointHistogram h) {
        BufferedImage img = new BufferedImage(h.valueBins(), h.gradientBins(), BufferedImage.TYPE_INT_RGB);
        double top = Math.log1p((double) h.maxCount());
        for (int b = 0; b < h.gradientBins(); b++) {
            for (int a = 0; a < h.valueBins(); a++) {
                double t = top > 0 ? Math.log1p((double) h.count(a, b)) / top : 0;
                int g = (int) Math.round(40 + 215 * Math.sqrt(t)) * (h.count(a, b) > 0 ? 1 : 0);
                img.setRGB(a, h.gradientBins() - 1 - b, (g << 16) | (g << 8) | g);
            }
        }
        return img;
    }

    Rectangle plot() {
        return new Rectangle(LEFT, TOP, Math.max(1, getWidth() - LEFT - RIGHT), Math.max(1, getHeight() - TOP - BOTTOM));
    }

    /** The height of gradient magnitude {@code m}. */
    int yOf(double m) {
        Rectangle p = plot();
        return p.y + p.height - (int) Math.round(m / maxGradient() * p.height);
    }

    double gradientAt(int y) {
        Rectangle p = plot();
        return maxGradient() * Math.max(0, Math.min(1, (p.y + p.height - y) / (double) p.height));
    }

    /** "value 1234 · |∇f| 56 · 78 voxels" for the cursor at (x, y). */
    String readoutAt(int x, int y) {
        if (histogram == null) {
            return " ";
        }
        double v = valueAt(x);
        double m = gradientAt(y);
        int a = (int) Math.min(histogram.valueBins() - 1, Math.max(0, Math.floor((x - plot().x) / (double) plot().width * histogram.valueBins())));
        int b = (int) Math.min(histogram.gradientBins() - 1, Math.max(0, Math.floor(m / maxGradient() * histogram.gradientBins())));
        return "value " + NumberSpinner.format(v) + "  ·  |∇f| " + NumberSpinner.format(m) + "  ·  " + histogram.count(a, b) + " voxels";
    }

    double maxGradient() {
        return histogram != null && histogram.maxGradient() > 0 ? histogram.maxGradient() : 1;
    }

    int xOf(double value) {
        Rectangle p = plot();
        double lo = histogram.minValue();
        double hi = histogram.maxValue() > lo ? histogram.maxValue() : lo + 1;
        return p.x + (int) Math.round((value - lo) / (hi - lo) * p.width);
    }

    double valueAt(int x) {
        Rectangle p = plot();
        double lo = histogram.minValue();
        double hi = histogram.maxValue() > lo ? histogram.maxValue() : lo + 1;
        return lo + Math.max(0, Math.min(1, (x - p.x) / (double) p.width)) * (hi - lo);
    }

    int bottom() {
        Rectangle p = plot();
        return p.y + p.height;
    }

    int top() {
        return plot().y;
    }

    private static boolean near(int x, int y, int hx, int hy) {
        return Math.abs(x - hx) <= HANDLE + 2 && Math.abs(y - hy) <= HANDLE + 2;
    }

    /**
     * Where the handle of widget {@code w}'s top corner on {@code side} (+1 right, −1 left) is drawn and grabbed: at
     * the corner, or where the top edge leaves the plot when the corner lies beyond it (a wide radius puts both
     * there; the data's default has its corners far out), so that a radius can always be dragged.
     */
    int cornerHandle(TriangleWidget w, int side) {
        Rectangle p = plot();
        return Math.max(p.x, Math.min(p.x + p.width, xOf(w.baseIntensity() + side * w.radius() * maxGradient())));
    }

    private Polygon triangle(TriangleWidget w) {
        int base = xOf(w.baseIntensity());
        int left = xOf(w.baseIntensity() - w.radius() * maxGradient());
        int right = xOf(w.baseIntensity() + w.radius() * maxGradient());
        return new Polygon(new int[] {base, right, left}, new int[] {bottom(), top(), top()}, 3);
    }

    @Override
    protected void paintComponent(Graphics g0) {
        Graphics2D g = (Graphics2D) g0.create();
        g.setColor(new Color(0x20, 0x22, 0x26));
        g.fillRect(0, 0, getWidth(), getHeight());
        if (tf == null || histogram == null) {
            if (tf != null) {
                g.setColor(new Color(0xB0, 0xB4, 0xBC));
                g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
                g.drawString(waitingText, 12, 24);
            }
            g.dispose();
            return;
        }
        Rectangle p = plot();
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        g.drawImage(backdrop, p.x, p.y, p.width, p.height, null);
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        Rectangle clip = g.getClipBounds();
        g.clipRect(p.x, p.y - HANDLE, p.width + 1, p.height + 2 * HANDLE);
        for (int i = 0; i < tf.size(); i++) {
            TriangleWidget w = tf.widget(i);
            Polygon t = triangle(w);
            g.setColor(new Color((float) w.r(), (float) w.g(), (float) w.b(), (float) (0.15 + 0.4 * w.opacity())));
            g.fillPolygon(t);
            g.setStroke(new BasicStroke(i == selected ? 2.2f : 1.2f));
            g.setColor(i == selected ? Color.YELLOW : Color.WHITE);
            g.drawPolygon(t);
            g.fillOval(t.xpoints[0] - HANDLE, t.ypoints[0] - HANDLE, 2 * HANDLE, 2 * HANDLE);
            int right = cornerHandle(w, 1);
            int left = cornerHandle(w, -1);
            g.fillRect(right - HANDLE / 2 - 1, t.ypoints[1] - 1, HANDLE + 2, HANDLE + 2);
            g.fillRect(left - HANDLE / 2 - 1, t.ypoints[2] - 1, HANDLE + 2, HANDLE + 2);
        }
        g.setClip(clip);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setFont(getFont().deriveFont(java.awt.Font.PLAIN, 11f));
        double lo = histogram.minValue();
        double hi = histogram.maxValue() > lo ? histogram.maxValue() : lo + 1;
        Axes.drawHorizontal(g, p, p.y + p.height + 1, lo, hi, this::xOf, xTitle);
        Axes.drawVertical(g, p, 0, maxGradient(), this::yOf, yTitle);
        EditorKeys.paintFrame(g, this);
        g.dispose();
    }
}
