package volvis.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.RenderingHints;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.geom.Path2D;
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
 * The 1D transfer-function editor: the histogram (linear or log), the control points joined by the
 * opacity curve, and a colour bar. Click adds a point, drag moves it (kept between its neighbours; the
 * end points move vertically only), right click or Delete removes it, double click picks its colour.
 */
final class TransferFunctionView extends JComponent {
    static final int POINT_RADIUS = 5;
    private static final int BAR_HEIGHT = 18;
    private static final int PAD = 10;

    /** Hears which point is selected (−1 for none). */
    interface SelectionListener {
        void selected(int index);
    }

    private final ViewerState state;
    private TransferFunction tf;
    private Histogram histogram;
    private boolean logScale = true;
    private int selected = -1;
    private SelectionListener selectionListener = i -> { };

    TransferFunctionView(ViewerState state) {
        this.state = state;
        setName("tf-editor");
        setPreferredSize(new Dimension(380, 260));
        setFocusable(true);
        MouseAdapter m = new MouseAdapter() {
            private boolean dragging;

            @Override
            public void mousePressed(MouseEvent e) {
                requestFocusInWindow();
                if (tf == null) {
                    return;
                }
                int hit = pointAt(e.getX(), e.getY());
                if (SwingUtilities.isRightMouseButton(e)) {
                    if (hit > 0 && hit < tf.size() - 1) {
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
                if (hit < 0) {
                    Rectangle p = plot();
                    if (!p.contains(e.getX(), e.getY())) {
                        return;
                    }
                    double v = valueAt(e.getX());
                    TFColor c = tf.evaluate(v).withAlpha(opacityAt(e.getY()));
                    hit = tf.add(new ControlPoint(v, c));
                }
                select(hit);
                dragging = true;
                state.setAdjusting(true);
            }

            @Override
            public void mouseDragged(MouseEvent e) {
                if (dragging && selected >= 0) {
                    ControlPoint p = tf.point(selected);
                    boolean end = selected == 0 || selected == tf.size() - 1;
                    double v = end ? p.value() : valueAt(e.getX());
                    tf.set(selected, new ControlPoint(v, p.color().withAlpha(opacityAt(e.getY()))));
                    selectionListener.selected(selected);
                }
            }

            @Override
            public void mouseReleased(MouseEvent e) {
                if (dragging) {
                    dragging = false;
                    state.setAdjusting(false);
                }
            }
        };
        addMouseListener(m);
        addMouseMotionListener(m);
        getInputMap().put(KeyStroke.getKeyStroke(KeyEvent.VK_DELETE, 0), "delete-point");
        getInputMap().put(KeyStroke.getKeyStroke(KeyEvent.VK_BACK_SPACE, 0), "delete-point");
        getActionMap().put("delete-point", new AbstractAction() {
            @Override
            public void actionPerformed(java.awt.event.ActionEvent e) {
                deleteSelected();
            }
        });
    }

    void setSelectionListener(SelectionListener l) {
        selectionListener = l;
    }

    void bind(TransferFunction f, Histogram h) {
        if (tf != null) {
            tf.removeListener(repainter);
        }
        tf = f;
        histogram = h;
        tf.addListener(repainter);
        select(-1);
        repaint();
    }

    private final TransferFunction.Listener repainter = f -> repaint();

    void setLogScale(boolean on) {
        logScale = on;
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

    void deleteSelected() {
        if (tf != null && selected > 0 && selected < tf.size() - 1) {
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
        if (chosen != null) {
            float[] rgb = chosen.getRGBColorComponents(null);
            tf.set(selected, new ControlPoint(p.value(), c.withRgb(rgb[0], rgb[1], rgb[2])));
        }
    }

    /** The plot area, in component coordinates. */
    Rectangle plot() {
        return new Rectangle(PAD, PAD, Math.max(1, getWidth() - 2 * PAD), Math.max(1, getHeight() - 2 * PAD - BAR_HEIGHT - 4));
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

    int yOf(double opacity) {
        Rectangle p = plot();
        return p.y + (int) Math.round((1 - opacity) * p.height);
    }

    double valueAt(int x) {
        Rectangle p = plot();
        double t = Math.max(0, Math.min(1, (x - p.x) / (double) p.width));
        return lo() + t * (hi() - lo());
    }

    double opacityAt(int y) {
        Rectangle p = plot();
        return Math.max(0, Math.min(1, 1 - (y - p.y) / (double) p.height));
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
        g.setColor(new Color(0x20, 0x22, 0x26));
        g.fillRect(0, 0, getWidth(), getHeight());
        if (tf == null) {
            g.dispose();
            return;
        }
        Rectangle p = plot();
        g.setColor(new Color(0x2c, 0x2f, 0x35));
        g.fillRect(p.x, p.y, p.width, p.height);
        if (histogram != null && histogram.maxCount() > 0) {
            g.setColor(new Color(0x6a, 0x70, 0x7c));
            double top = logScale ? Math.log1p(histogram.maxCount()) : histogram.maxCount();
            int bins = histogram.bins();
            for (int b = 0; b < bins; b++) {
                long cnt = histogram.count(b);
                if (cnt == 0) {
                    continue;
                }
                double h = (logScale ? Math.log1p(cnt) : cnt) / top;
                int x0 = xOf(histogram.min() + b * (histogram.max() - histogram.min()) / bins);
                int x1 = Math.max(x0 + 1, xOf(histogram.min() + (b + 1) * (histogram.max() - histogram.min()) / bins));
                int hh = (int) Math.round(h * p.height);
                g.fillRect(x0, p.y + p.height - hh, x1 - x0, hh);
            }
        }
        // colour bar: colour over a checker-free dark ground, weighted by opacity
        int barY = p.y + p.height + 4;
        for (int x = p.x; x < p.x + p.width; x++) {
            TFColor c = tf.evaluate(valueAt(x));
            g.setColor(new Color((float) c.r(), (float) c.g(), (float) c.b()));
            g.drawLine(x, barY, x, barY + BAR_HEIGHT / 2);
            float a = (float) c.a();
            g.setColor(new Color((float) c.r() * a, (float) c.g() * a, (float) c.b() * a));
            g.drawLine(x, barY + BAR_HEIGHT / 2, x, barY + BAR_HEIGHT);
        }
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
        }
        g.dispose();
    }
}
