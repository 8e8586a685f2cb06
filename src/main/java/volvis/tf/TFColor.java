package volvis.tf;

/** A colour with opacity, each component in [0, 1]. */
public record TFColor(double r, double g, double b, double a) {
    public TFColor {
        if (!(inUnit(r) && inUnit(g) && inUnit(b) && inUnit(a))) {
            throw new IllegalArgumentException("colour components must lie in [0, 1]: " + r + ", " + g + ", " + b + ", " + a);
        }
    }

    private static boolean inUnit(double x) {
        return x >= 0 && x <= 1;
    }

    public TFColor withAlpha(double alpha) {
        return new TFColor(r, g, b, alpha);
    }

    public TFColor withRgb(double red, double green, double blue) {
        return new TFColor(red, green, blue, a);
    }

    /** Component-wise linear interpolation: (1 − t) this + t other. */
    public TFColor lerp(TFColor other, double t) {
        return new TFColor(r + t * (other.r - r), g + t * (other.g - g), b + t * (other.b - b), a + t * (other.a - a));
    }
}
