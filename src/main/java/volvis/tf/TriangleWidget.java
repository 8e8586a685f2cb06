package volvis.tf;

/**
 * One of Levoy's "isovalue contour surface" classifiers (Levoy 1988, eq. 3): a triangle in the
 * (intensity, gradient magnitude) plane with its apex at intensity {@code baseIntensity} (f_v) on the
 * |∇f| = 0 axis, widening by {@code radius} (r) intensity units per unit of gradient magnitude, with
 * peak opacity {@code opacity} (α_v) and its own colour. The opacity it gives (eq. 3) is computed where
 * the renderer computes it, {@link TransferFunction2D.Packed#classify}.
 */
public record TriangleWidget(double baseIntensity, double radius, double opacity, double r, double g, double b) {
    public TriangleWidget {
        if (!Double.isFinite(baseIntensity)) {
            throw new IllegalArgumentException("base intensity must be finite");
        }
        // a radius of 0 would make eq. 3 divide 0 by 0 at f = f_v (a NaN opacity); its band would be a line
        if (!(radius > 0) || Double.isInfinite(radius)) {
            throw new IllegalArgumentException("radius must be positive (intensity units per unit of gradient magnitude): " + radius);
        }
        for (double c : new double[] {opacity, r, g, b}) {
            if (!(c >= 0 && c <= 1)) {
                throw new IllegalArgumentException("opacity and colour must lie in [0, 1]: " + c);
            }
        }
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
