package volvis.gui;

import java.awt.Color;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.geom.AffineTransform;
import java.util.function.DoubleToIntFunction;

/** Ticks and labels for the editors' axes: steps of 1, 2 or 5 times a power of ten. */
final class Axes {
    static final Color TEXT = new Color(0xc8, 0xcc, 0xd4);
    static final Color TICK = new Color(0x8a, 0x90, 0x9c);

    private Axes() {
    }

    /** A step of 1, 2 or 5 x 10^k giving at most {@code most} ticks over [lo, hi]. */
    static double step(double lo, double hi, int most) {
        double span = hi - lo;
        if (!(span > 0) || !Double.isFinite(span)) {
            return 1;
        }
        double raw = span / Math.max(1, most);
        double p = Math.pow(10, Math.floor(Math.log10(raw)));
        for (double m : new double[] {1, 2, 5, 10}) {
            if (m * p >= raw) {
                return m * p;
            }
        }
        return 10 * p;
    }

    /** A tick label for {@code v} on an axis of step {@code step}: just the digits the step needs. */
    static String label(double v, double step) {
        if (Math.abs(v) < step * 1e-6) {
            return "0";
        }
        double a = Math.abs(v);
        if (a >= 1e5 || a < 1e-3) {
            String s = String.format(java.util.Locale.ROOT, "%.2e", v);
            String[] parts = s.split("e");
            String mant = parts[0].replaceFirst("\\.?0+$", "");
            return mant + "e" + Integer.parseInt(parts[1]);
        }
        int decimals = (int) Math.max(0, Math.ceil(-Math.log10(step) - 1e-9));
        return String.format(java.util.Locale.ROOT, "%." + decimals + "f", v);
    }

    /** Ticks and labels along the bottom edge {@code y} of an axis from {@code lo} to {@code hi}. */
    static void drawHorizontal(Graphics2D g, Rectangle plot, int y, double lo, double hi, DoubleToIntFunction xOf, String title) {
        FontMetrics fm = g.getFontMetrics();
        double step = step(lo, hi, Math.max(2, plot.width / 70));
        g.setColor(TICK);
        g.drawLine(plot.x, y, plot.x + plot.width, y);
        for (double v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) {
            int x = xOf.applyAsInt(v);
            g.setColor(TICK);
            g.drawLine(x, y, x, y + 4);
            String s = label(v, step);
            int w = fm.stringWidth(s);
            int tx = Math.max(plot.x - 4, Math.min(plot.x + plot.width + 4 - w, x - w / 2));
            g.setColor(TEXT);
            g.drawString(s, tx, y + 5 + fm.getAscent());
        }
        g.setColor(TEXT);
        g.drawString(title, plot.x + plot.width - fm.stringWidth(title), y + 6 + fm.getAscent() + fm.getHeight());
    }

    /** Ticks and labels along the left edge of the plot for [lo, hi], and the title turned upright. */
    static void drawVertical(Graphics2D g, Rectangle plot, double lo, double hi, DoubleToIntFunction yOf, String title) {
        FontMetrics fm = g.getFontMetrics();
        double step = step(lo, hi, Math.max(2, plot.height / 40));
        g.setColor(TICK);
        g.drawLine(plot.x - 1, plot.y, plot.x - 1, plot.y + plot.height);
        for (double v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) {
            int y = yOf.applyAsInt(v);
            g.setColor(TICK);
            g.drawLine(plot.x - 5, y, plot.x - 1, y);
            String s = label(v, step);
            g.setColor(TEXT);
            int ty = Math.max(plot.y + fm.getAscent() - 2, Math.min(plot.y + plot.height + 2, y + fm.getAscent() / 2 - 1));
            g.drawString(s, plot.x - 7 - fm.stringWidth(s), ty);
        }
        AffineTransform saved = g.getTransform();
        g.translate(fm.getAscent(), plot.y + plot.height / 2 + fm.stringWidth(title) / 2);
        g.rotate(-Math.PI / 2);
        g.setColor(TEXT);
        g.drawString(title, 0, 0);
        g.setTransform(saved);
    }
}
