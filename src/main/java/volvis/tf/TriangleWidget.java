package volvis.tf;

/**
 * One of Levoy's "isovalue contour surface" classifiers (Levoy 1988, eq. 3): a triangle in the
 * (intensity, gradient magnitude) plane with its apex at intensity {@code baseIntensity} (f_v) on the
 * |∇f| = 0 axis, widening by {@code radius} (r) intensity units per unit of gradient magnitude, with
 * peak opacity {@code opacity} (α_v) and its own colour.
 */
public record TriangleWidget(double baseIntensity, double radius, double opacity, double r, double g, double b) {
    public TriangleWidget {
        if (!Double.isFinite(baseIntensity)) {
            throw new IllegalArgumentException("base intensity must be finite");
        }
        if (!(radius >= 0) || Double.isInfinite(radius)) {
            throw new IllegalArgumentException("radius must be zero or positive: " + radius);
        }
        for (double c : new double[] {opacity, r, g, b}) {
            if (!(c >= 0 && c <= 1)) {
                throw new IllegalArgumentException("opacity and colour must lie in [0, 1]: " + c);
            }
        }
    }

    /**
     * Levoy's eq. 3: α_v where |∇f| = 0 and f = f_v; α_v (1 − |f_v − f| / (r |∇f|)) where |∇f| > 0 and
     * |f_v − f| ≤ r |∇f|; 0 elsewhere.
     */
    public static double opacity(double f, double gradMagnitude, double fv, double r, double alphaV) {
        double d = Math.abs(fv - f);
        if (gradMagnitude <= 0) {
            return d == 0 ? alphaV : 0;
        }
        double band = r * gradMagnitude;
        return d <= band ? alphaV * (1 - d / band) : 0;
    }

    public double opacityAt(double f, double gradMagnitude) {
        return opacity(f, gradMagnitude, baseIntensity, radius, opacity);
    }

    public TriangleWidget withBase(double f) {
        return new TriangleWidget(f, radius, opacity, r, g, b);
    }

    public TriangleWidget withRadius(double rad) {
        return new TriangleWidget(baseIntensity, rad, opacity, r, g, b);
    }

    public TriangleWidget withOpacity(double a) {
        return new TriangleWidget(baseIntensity, radius, a, r, g, b);
    }

    public TriangleWidget withColor(double red, double green, double blue) {
        return new TriangleWidget(baseIntensity, radius, opacity, red, green, blue);
    }
}
