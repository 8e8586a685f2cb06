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
 * edge at ± radius x the largest magnitude. Drag the base to move the intensity, a top corner to change
 * the radius; click inside a widget to select it.
 */
final class TransferFunction2DView extends JComponent {
    private static final int PAD = 10;
    static final int HANDLE = 6;

    interface SelectionListener {
        void selected(int index);
    }

    private enum Grab { NONE, BASE, RADIUS }

    private final ViewerState state;
    private TransferFunction2D tf;
    private JointHistogram histogram;
    private BufferedImage backdrop;
    private int selected = -1;
    private SelectionListener selectionListener = i -> { };
    private final TransferFunction2D.Listener repainter = f -> repaint();

    TransferFunction2DView(ViewerState state) {
        this.state = state;
        setName("tf2d-editor");
        setPreferredSize(new Dimension(380, 300));
        MouseAdapter m = new MouseAdapter() {
            private Grab grab = Grab.NONE;

            @Override
            public void mousePressed(MouseEvent e) {
                if (tf == null) {
                    return;
                }
                grab = Grab.NONE;
                for (int i = tf.size() - 1; i >= 0 && grab == Grab.NONE; i--) {
                    TriangleWidget w = tf.widget(i);
                    if (near(e.getX(), e.getY(), xOf(w.baseIntensity()), bottom())) {
                        select(i);
                        grab = Grab.BASE;
                    } else if (near(e.getX(), e.getY(), xOf(w.baseIntensity() + w.radius() * maxGradient()), top())
                            || near(e.getX(), e.getY(), xOf(w.baseIntensity() - w.radius() * maxGradient()), top())) {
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
                    state.setAdjusting(true);
                }
            }

            @Override
            public void mouseDragged(MouseEvent e) {
                if (grab == Grab.NONE || selected < 0) {
                    return;
                }
                TriangleWidget w = tf.widget(selected);
                if (grab == Grab.BASE) {
                    tf.set(selected, w.withBase(valueAt(e.getX())));
                } else {
                    // a corner dragged onto the base keeps the thinnest band a pixel shows, never radius 0
                    double pixel = Math.abs(valueAt(1) - valueAt(0)) / maxGradient();
                    double r = Math.max(pixel, Math.abs(valueAt(e.getX()) - w.baseIntensity()) / maxGradient());
                    if (r > 0 && Double.isFinite(r)) {
                        tf.set(selected, w.withRadius(r));
                    }
                }
                selectionListener.selected(selected);
            }

            @Override
            public void mouseReleased(MouseEvent e) {
                if (grab != Grab.NONE) {
                    grab = Grab.NONE;
                    state.setAdjusting(false);
                }
            }
        };
        addMouseListener(m);
        addMouseMotionListener(m);
    }

    void setSelectionListener(SelectionListener l) {
        selectionListener = l;
    }

    void bind(TransferFunction2D f, JointHistogram h) {
        if (tf != null) {
            tf.removeListener(repainter);
        }
        tf = f;
        histogram = h;
        backdrop = image(h);
        tf.addListener(repainter);
        select(f.size() > 0 ? 0 : -1);
        repaint();
    }

    int selected() {
        return selected;
    }

    void select(int i) {
        selected = i;
        selectionListener.selected(i);
        repaint();
    }

    private static BufferedImage image(JointHistogram h) {
        BufferedImage img = new BufferedImage(h.valueBins(), h.gradientBins(), BufferedImage.TYPE_INT_RGB);
        double top = Math.log1p(h.maxCount());
        for (int b = 0; b < h.gradientBins(); b++) {
            for (int a = 0; a < h.valueBins(); a++) {
                double t = top > 0 ? Math.log1p(h.count(a, b)) / top : 0;
                int g = (int) Math.round(40 + 215 * Math.sqrt(t)) * (h.count(a, b) > 0 ? 1 : 0);
                img.setRGB(a, h.gradientBins() - 1 - b, (g << 16) | (g << 8) | g);
            }
        }
        return img;
    }

    Rectangle plot() {
        return new Rectangle(PAD, PAD, Math.max(1, getWidth() - 2 * PAD), Math.max(1, getHeight() - 2 * PAD));
    }

    private double maxGradient() {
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
            g.fillRect(t.xpoints[1] - HANDLE / 2 - 1, t.ypoints[1] - 1, HANDLE + 2, HANDLE + 2);
            g.fillRect(t.xpoints[2] - HANDLE / 2 - 1, t.ypoints[2] - 1, HANDLE + 2, HANDLE + 2);
        }
        g.setClip(clip);
        g.setColor(Color.LIGHT_GRAY);
        g.drawString("|∇f|", p.x + 4, p.y + 14);
        g.drawString("intensity →", p.x + p.width - 80, p.y + p.height - 6);
        g.dispose();
    }
}
