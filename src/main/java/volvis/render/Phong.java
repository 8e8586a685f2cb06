package volvis.render;

/**
 * The shading coefficients of DESIGN.md's model: one light at the eye, two-sided, Blinn-Phong's lobe.
 * With L = V the half vector H = (L + V) / |L + V| is V, so (N·H)^n = (N·V)^n, and a
 * colour c is lit as c (k_a + k_d |N·L|) + k_s |N·V|^n (white highlights), faded towards
 * c (k_a + k_d) where the gradient is weak; {@link Frame#lighting} applies it, the only place that does.
 * Nothing is clamped per sample: with k_a + k_d + k_s ≤ 1 and colours in [0, 1] a lit colour stays in
 * [0, 1], and the pixel is clamped in the end.
 */
public record Phong(double ambient, double diffuse, double specular, double shininess) {
    /** DESIGN.md's defaults, the same as the VTK anchor's. */
    public static final Phong DEFAULT = new Phong(0.1, 0.7, 0.2, 10);

    public Phong {
        if (!(ambient >= 0 && diffuse >= 0 && specular >= 0 && shininess >= 0)) {
            throw new IllegalArgumentException("Phong coefficients must be zero or positive");
        }
        // the ray loops light in float: a larger coefficient would be infinite there, and 0 times it NaN
        if (!(ambient <= Float.MAX_VALUE && diffuse <= Float.MAX_VALUE && specular <= Float.MAX_VALUE && shininess <= Float.MAX_VALUE)) {
            throw new IllegalArgumentException("Phong coefficients must be finite floats (at most " + Float.MAX_VALUE + ")");
        }
    }

    /** A table of c^n for c = N·V in [0, 1], {@code size} entries, for the inner loop. */
    float[] specularTable(int size) {
        float[] t = new float[size];
        for (int i = 0; i < size; i++) {
            t[i] = (float) Math.pow(i / (double) (size - 1), shininess);
        }
        // a grazing normal gives no highlight, whatever the shininess (0^0 would be 1)
        t[0] = 0f;
        return t;
    }
}
