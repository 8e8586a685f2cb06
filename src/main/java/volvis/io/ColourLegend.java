package volvis.io;

import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.util.Locale;
import volvis.render.ColourMap;
import volvis.render.RenderResult;
import volvis.render.RenderSettings;
import volvis.tf.TransferFunction;
import volvis.volume.Volume;

/**
 * A colour legend: a vertical bar of the colour map over the value window, the window's maximum above
 * it and minimum below, the field's name on top, on a dark box in the image's lower right corner (in an image
 * smaller than {@link #COMPACT_BELOW} pixels, the two values beside the bar and no name). The
 * window shows it over the view, and saved images and {@code render} carry it, so that a MIP or a
 * slice can be read quantitatively.
 *
 * @param colours the map's colours over the window, lowest first (opaque ARGB)
 * @param lo      the value at the bar's foot
 * @param hi      the value at its head
 * @param name    the field's name
 */
public record ColourLegend(int[] colours, double lo, double hi, String name) {
    private static final int ENTRIES = 256;
    /** Images whose shorter side is below this many pixels get the compact legend ({@link #drawCompact}). */
    static final int COMPACT_BELOW = 256;

    /**
     * The legend for a frame of {@code v} with {@code s}, or null where none is drawn: the settings ask
     * for none, or the mode does not use the colour map.
     */
    public static ColourLegend of(Volume v, TransferFunction tf, RenderSettings s) {
        if (!s.legend() || !s.mode().usesColourMap()) {
            return null;
        }
        ColourMap m = s.colourMap();
        // the transfer function's colours are of the values themselves, not of a window
        float[] w = m == ColourMap.TRANSFER_FUNCTION ? ColourMap.window(v) : ColourMap.window(v, s);
        return new ColourLegend(m.legendColours(ENTRIES, w, tf), w[0], w[1], v.name());
    }

    /** {@code r} as an image with {@code legend} drawn in (none if null). */
    public static BufferedImage image(RenderResult r, ColourLegend legend) {
        BufferedImage img = Png.image(r);
        if (legend != null) {
            Graphics2D g = img.createGraphics();
            legend.draw(g, 0, 0, img.getWidth(), img.getHeight());
            g.dispose();
        }
        return img;
    }

    /** Draws the legend into the lower right corner of the w x h image area at (x, y). */
    public void draw(Graphics2D g, int x, int y, int w, int h) {
        Graphics2D g2 = (Graphics2D) g.create();
        try {
            g2.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            int side = Math.min(w, h);
            g2.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, Math.max(9, Math.min(16, side / 28))));
            FontMetrics fm = g2.getFontMetrics();
            String[] ends = ends(lo, hi);
            String bottom = ends[0];
            String top = ends[1];
            String title = name != null ? name : "";
            int barW = Math.max(6, side / 40);
            int pad = Math.max(3, side / 100);
            if (side < COMPACT_BELOW) {
                drawCompact(g2, fm, x + w, y + h, h, barW, pad, top, bottom);
                return;
            }
            int barH = Math.max(24, h / 3);
            int text = Math.max(fm.stringWidth(title), Math.max(fm.stringWidth(top), fm.stringWidth(bottom)));
            int boxW = Math.max(barW, text) + 2 * pad;
            int boxH = barH + 3 * fm.getHeight() + 2 * pad;
            int bx = x + w - boxW - pad;
            int by = y + h - boxH - pad;
            g2.setColor(new Color(0, 0, 0, 160));
            g2.fillRect(bx, by, boxW, boxH);
            g2.setColor(Color.WHITE);
            int ty = by + pad + fm.getAscent();
            g2.drawString(title, bx + pad, ty);
            g2.drawString(top, bx + pad, ty + fm.getHeight());
            int barX = bx + (boxW - barW) / 2;
            int barY = by + pad + 2 * fm.getHeight();
            // the head of the bar is the top of the map
            paintBar(g2, barX, barY, barW, barH);
            g2.setColor(Color.WHITE);
            g2.drawString(bottom, bx + pad, barY + barH + fm.getAscent());
        } finally {
            g2.dispose();
        }
    }

    /**
     * The legend of a small image, which the full one would cover a third of: no title, and the two values to the left of
     * a bar a quarter of the image high (or 24 pixels, or the two lines), the maximum at its head, the minimum at its foot,
     * in a box a pad from the corner ({@code right}, {@code bottom}).
     */
    private void drawCompact(Graphics2D g2, FontMetrics fm, int right, int bottom, int h, int barW, int pad, String top, String foot) {
        int barH = Math.max(Math.max(24, h / 4), 2 * fm.getHeight());
        int text = Math.max(fm.stringWidth(top), fm.stringWidth(foot));
        int boxW = text + barW + 3 * pad;
        int boxH = barH + 2 * pad;
        int bx = right - boxW - pad;
        int by = bottom - boxH - pad;
        g2.setColor(new Color(0, 0, 0, 160));
        g2.fillRect(bx, by, boxW, boxH);
        int barX = bx + 2 * pad + text;
        int barY = by + pad;
        paintBar(g2, barX, barY, barW, barH);
        g2.setColor(Color.WHITE);
        g2.drawString(top, bx + pad, barY + fm.getAscent());
        g2.drawString(foot, bx + pad, barY + barH - fm.getDescent());
    }

    /** The map's colours from its top at the bar's head (y) to its foot. */
    private void paintBar(Graphics2D g2, int barX, int barY, int barW, int barH) {
        for (int row = 0; row < barH; row++) {
            int e = (int) Math.round((barH - 1 - row) / (double) Math.max(1, barH - 1) * (colours.length - 1));
            g2.setColor(new Color(colours[e], false));
            g2.fillRect(barX, barY + row, barW, 1);
        }
    }

    /**
     * The bar's two ends, {lo, hi}, in one notation: where either needs an exponent, both have one (1e+06 and 4.01e+08, not
     * 1000000 and 4.010e+08), with four significant digits and no trailing zeros in the mantissa.
     */
    static String[] ends(double lo, double hi) {
        // an end within a ten-thousandth of the range from zero is zero at the bar's precision: a field whose least value is
        // 4.6e-15 of a range to 0.6 reads 0 to 0.5963, not 4.618e-15 to 5.963e-01
        double zero = 1e-4 * (hi - lo);
        lo = Math.abs(lo) < zero ? 0 : lo;
        hi = Math.abs(hi) < zero ? 0 : hi;
        String a = number(lo);
        String b = number(hi);
        if (a.contains("e") == b.contains("e") && !a.contains("e")) {
            return new String[] {a, b};
        }
        return new String[] {scientific(lo), scientific(hi)};
    }

    private static String scientific(double v) {
        if (v == 0) {
            return "0";
        }
        String s = String.format(Locale.ROOT, "%.3e", v);
        int e = s.indexOf('e');
        String mantissa = s.substring(0, e);
        if (mantissa.contains(".")) {
            mantissa = mantissa.replaceAll("0+$", "").replaceAll("\\.$", "");
        }
        return mantissa + s.substring(e);
    }

    /** Four significant digits, without trailing zeros: 0, 255, 1.234e+08. */
    static String number(double v) {
        if (v == Math.rint(v) && Math.abs(v) < 1e7) {
            return String.format(Locale.ROOT, "%d", (long) v);
        }
        String s = String.format(Locale.ROOT, "%.4g", v);
        if (s.contains("e")) {
            return s;
        }
        return s.contains(".") ? s.replaceAll("0+$", "").replaceAll("\\.$", "") : s;
    }
}
