package volvis.tf;

import java.util.Locale;

/**
 * How a 1D transfer function blends the colours between two control points: the colour spaces of ParaView's presets
 * ({@code ColorSpace}). The opacity always blends linearly.
 * <ul>
 *   <li>RGB: each component linearly.
 *   <li>HSV: hue, saturation and value linearly, the hue the shorter way round its circle.
 *   <li>Lab: linearly in CIELAB (sRGB, D65 white), so that equal steps look about equally different.
 *   <li>Diverging: Moreland's diverging blend ("Diverging Color Maps for Scientific Visualization", 2009): linearly in
 *       his Msh coordinates of CIELAB, through an unsaturated white between two saturated colours of hues far apart,
 *       and with the hue of an unsaturated end turned towards the saturated one. The thresholds are VTK's, which
 *       ParaView's presets are drawn with: hues more than 0.33 pi apart (the paper's pi / 3), and the turn's
 *       direction changing at a hue of -0.3 pi (the paper's -pi / 3).
 *   <li>Step: no blend; as VTK's Step, an interval between two points takes the colour of its second point.
 * </ul>
 * ParaView's "Lab/CIEDE2000" (a path of equal perceived steps) and "Prolab" (a perceptual space of its own) are read
 * as Lab, which both approach; they are written back as Lab.
 */
public enum ColourSpace {
    RGB("RGB"), HSV("HSV"), LAB("Lab"), DIVERGING("Diverging"), STEP("Step");

    private final String paraViewName;

    ColourSpace(String paraViewName) {
        this.paraViewName = paraViewName;
    }

    /** The name ParaView's presets give it. */
    public String paraViewName() {
        return paraViewName;
    }

    /** The space ParaView's {@code ColorSpace} name stands for (any case; "Lab/CIEDE2000" and "Prolab" are Lab), or null if none. */
    public static ColourSpace ofParaViewName(String name) {
        String n = name.trim().toLowerCase(Locale.ROOT);
        if (n.equals("lab/ciede2000") || n.equals("prolab")) {
            return LAB;
        }
        for (ColourSpace c : values()) {
            if (c.paraViewName.toLowerCase(Locale.ROOT).equals(n)) {
                return c;
            }
        }
        return null;
    }

    /** The colour a fraction {@code t} (0 to 1) of the way from {@code a} to {@code b}, its opacity linear; the ends exactly. */
    public TFColor blend(TFColor a, TFColor b, double t) {
        if (t <= 0) {
            return a;
        }
        if (t >= 1) {
            return b;
        }
        double alpha = a.a() + t * (b.a() - a.a());
        double[] c = switch (this) {
            case RGB -> new double[] {a.r() + t * (b.r() - a.r()), a.g() + t * (b.g() - a.g()), a.b() + t * (b.b() - a.b())};
            case HSV -> hsv(a, b, t);
            case LAB -> fromLab(lerp(toLab(a), toLab(b), t));
            case DIVERGING -> diverging(a, b, t);
            case STEP -> new double[] {b.r(), b.g(), b.b()};
        };
        return new TFColor(unit(c[0]), unit(c[1]), unit(c[2]), unit(alpha));
    }

    private static double unit(double x) {
        return x > 0 ? (x < 1 ? x : 1) : 0;
    }

    private static double[] lerp(double[] p, double[] q, double t) {
        return new double[] {p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])};
    }

    // ---- HSV

    private static double[] hsv(TFColor a, TFColor b, double t) {
        double[] p = toHsv(a.r(), a.g(), a.b());
        double[] q = toHsv(b.r(), b.g(), b.b());
        // the shorter way round: hues in [0, 1), at most half a turn apart
        if (q[0] - p[0] > 0.5) {
            p[0] += 1;
        } else if (p[0] - q[0] > 0.5) {
            q[0] += 1;
        }
        double[] h = lerp(p, q, t);
        h[0] -= Math.floor(h[0]);
        return fromHsv(h[0], h[1], h[2]);
    }

    static double[] toHsv(double r, double g, double b) {
        double max = Math.max(r, Math.max(g, b));
        double min = Math.min(r, Math.min(g, b));
        double d = max - min;
        double h = 0;
        if (d > 0) {
            if (max == r) {
                h = (g - b) / d / 6;
            } else if (max == g) {
                h = (2 + (b - r) / d) / 6;
            } else {
                h = (4 + (r - g) / d) / 6;
            }
            h -= Math.floor(h);
        }
        return new double[] {h, max > 0 ? d / max : 0, max};
    }

    static double[] fromHsv(double h, double s, double v) {
        double x = 6 * (h - Math.floor(h));
        int sector = Math.min(5, (int) x);
        double f = x - sector;
        double p = v * (1 - s);
        double q = v * (1 - s * f);
        double u = v * (1 - s * (1 - f));
        return switch (sector) {
            case 0 -> new double[] {v, u, p};
            case 1 -> new double[] {q, v, p};
            case 2 -> new double[] {p, v, u};
            case 3 -> new double[] {p, q, v};
            case 4 -> new double[] {u, p, v};
            default -> new double[] {v, p, q};
        };
    }

    // ---- CIELAB (sRGB primaries and transfer curve, D65 white)

    /** Linear sRGB to XYZ, row major (IEC 61966-2-1's primaries, D65). */
    private static final double[] TO_XYZ = {
        0.4124564, 0.3575761, 0.1804375,
        0.2126729, 0.7151522, 0.0721750,
        0.0193339, 0.1191920, 0.9503041};
    /** Its inverse, computed, so that a colour comes back from Lab as it went in. */
    private static final double[] FROM_XYZ = inverse(TO_XYZ);
    /** D65 white: XYZ of sRGB's white, so that white is L* 100, a* = b* = 0. */
    private static final double XN = TO_XYZ[0] + TO_XYZ[1] + TO_XYZ[2];
    private static final double YN = TO_XYZ[3] + TO_XYZ[4] + TO_XYZ[5];
    private static final double ZN = TO_XYZ[6] + TO_XYZ[7] + TO_XYZ[8];

    private static double[] inverse(double[] m) {
        double a = m[4] * m[8] - m[5] * m[7];
        double b = m[5] * m[6] - m[3] * m[8];
        double c = m[3] * m[7] - m[4] * m[6];
        double det = m[0] * a + m[1] * b + m[2] * c;
        return new double[] {
            a / det, (m[2] * m[7] - m[1] * m[8]) / det, (m[1] * m[5] - m[2] * m[4]) / det,
            b / det, (m[0] * m[8] - m[2] * m[6]) / det, (m[2] * m[3] - m[0] * m[5]) / det,
            c / det, (m[1] * m[6] - m[0] * m[7]) / det, (m[0] * m[4] - m[1] * m[3]) / det};
    }

    private static double linear(double c) {
        return c > 0.04045 ? Math.pow((c + 0.055) / 1.055, 2.4) : c / 12.92;
    }

    private static double encoded(double c) {
        return c > 0.0031308 ? 1.055 * Math.pow(c, 1 / 2.4) - 0.055 : 12.92 * c;
    }

    private static double f(double x) {
        return x > 216.0 / 24389 ? Math.cbrt(x) : (24389.0 / 27 * x + 16) / 116;
    }

    private static double fInverse(double y) {
        double cube = y * y * y;
        return cube > 216.0 / 24389 ? cube : (116 * y - 16) * 27 / 24389;
    }

    static double[] toLab(TFColor c) {
        double r = linear(c.r());
        double g = linear(c.g());
        double b = linear(c.b());
        double[] m = TO_XYZ;
        double x = m[0] * r + m[1] * g + m[2] * b;
        double y = m[3] * r + m[4] * g + m[5] * b;
        double z = m[6] * r + m[7] * g + m[8] * b;
        double fx = f(x / XN);
        double fy = f(y / YN);
        double fz = f(z / ZN);
        return new double[] {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
    }

    static double[] fromLab(double[] lab) {
        double fy = (lab[0] + 16) / 116;
        double x = XN * fInverse(fy + lab[1] / 500);
        double y = YN * fInverse(fy);
        double z = ZN * fInverse(fy - lab[2] / 200);
        double[] m = FROM_XYZ;
        double r = m[0] * x + m[1] * y + m[2] * z;
        double g = m[3] * x + m[4] * y + m[5] * z;
        double b = m[6] * x + m[7] * y + m[8] * z;
        return new double[] {encoded(unit(r)), encoded(unit(g)), encoded(unit(b))};
    }

    // ---- Moreland's Msh

    private static double[] toMsh(TFColor c) {
        double[] lab = toLab(c);
        double m = Math.sqrt(lab[0] * lab[0] + lab[1] * lab[1] + lab[2] * lab[2]);
        double s = m > 0 ? Math.acos(Math.max(-1, Math.min(1, lab[0] / m))) : 0;
        double h = s > 0 ? Math.atan2(lab[2], lab[1]) : 0;
        return new double[] {m, s, h};
    }

    private static double[] fromMsh(double[] msh) {
        double m = msh[0];
        return fromLab(new double[] {m * Math.cos(msh[1]), m * Math.sin(msh[1]) * Math.cos(msh[2]), m * Math.sin(msh[1]) * Math.sin(msh[2])});
    }

    /** The hue for an unsaturated colour of magnitude {@code m} blended with the saturated {@code saturated}. */
    private static double adjustHue(double[] saturated, double m) {
        if (saturated[0] >= m - 0.1) {
            return saturated[2];
        }
        double spin = saturated[1] * Math.sqrt(m * m - saturated[0] * saturated[0]) / (saturated[0] * Math.sin(saturated[1]));
        return saturated[2] > -0.3 * Math.PI ? saturated[2] + spin : saturated[2] - spin;
    }

    private static final double SATURATED = 0.05;

    /**
     * Whether the Diverging blend from {@code a} to {@code b} passes through white half way (both saturated, their hues
     * more than 0.33 pi apart).
     */
    public static boolean divergesThroughWhite(TFColor a, TFColor b) {
        return throughWhite(toMsh(a), toMsh(b));
    }

    private static boolean throughWhite(double[] p, double[] q) {
        double turn = Math.abs(p[2] - q[2]);
        if (turn > Math.PI) {
            turn = 2 * Math.PI - turn;
        }
        return p[1] > SATURATED && q[1] > SATURATED && turn > 0.33 * Math.PI;
    }

    private static double[] diverging(TFColor a, TFColor b, double t) {
        double[] p = toMsh(a);
        double[] q = toMsh(b);
        final double saturated = SATURATED;
        if (throughWhite(p, q)) {
            // through white, as bright as the brighter end and at least 88
            double[] white = {Math.max(88, Math.max(p[0], q[0])), 0, 0};
            if (t < 0.5) {
                q = white;
                t = 2 * t;
            } else {
                p = white;
                t = 2 * t - 1;
            }
        }
        if (p[1] < saturated && q[1] > saturated) {
            p[2] = adjustHue(q, p[0]);
        } else if (q[1] < saturated && p[1] > saturated) {
            q[2] = adjustHue(p, q[0]);
        }
        return fromMsh(lerp(p, q, t));
    }
}
