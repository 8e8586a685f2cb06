package volvis.render;

/**
 * One surface of the isosurface mode: where the reconstructed field crosses {@code value}, drawn in
 * colour (red, green, blue), each in [0, 1], with opacity {@code opacity} in [0, 1] (a surface, so not
 * corrected for the step: a ray that crosses it once passes 1 − opacity of the light behind).
 */
public record Isosurface(double value, double red, double green, double blue, double opacity) {
    public Isosurface {
        if (!Double.isFinite(value)) {
            throw new IllegalArgumentException("an isovalue must be a finite number: " + value);
        }
        if (!(red >= 0 && red <= 1 && green >= 0 && green <= 1 && blue >= 0 && blue <= 1)) {
            throw new IllegalArgumentException("an isosurface's colour components must lie in [0, 1]");
        }
        if (!(opacity >= 0 && opacity <= 1)) {
            throw new IllegalArgumentException("an isosurface's opacity must lie in [0, 1]: " + opacity);
        }
    }

    /** An opaque white surface at {@code value}. */
    public static Isosurface at(double value) {
        return new Isosurface(value, 1, 1, 1, 1);
    }

    /** This surface moved to {@code v}, its colour and opacity kept. */
    public Isosurface withValue(double v) {
        return new Isosurface(v, red, green, blue, opacity);
    }
}
