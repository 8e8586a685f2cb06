package volvis.render;

/**
 * Phong's illumination with the light at the eye (L = V): I = k_a + k_d (L·N) + k_s (V·R)^α, where
 * R = 2 (N·L) N − L, so V·R = 2 (N·L)² − 1. Lit from both sides: N·L is taken as |N·L|, so that
 * surfaces seen from behind are not black. Colour c becomes c (k_a + k_d |N·L|) + k_s (V·R)^α
 * (white highlights), each channel clamped to 1.
 */
public record Phong(double ambient, double diffuse, double specular, double shininess) {
    /** DESIGN.md's defaults, the same as the VTK anchor's. */
    public static final Phong DEFAULT = new Phong(0.1, 0.7, 0.2, 10);

    public Phong {
        if (!(ambient >= 0 && diffuse >= 0 && specular >= 0 && shininess >= 0)) {
            throw new IllegalArgumentException("Phong coefficients must be zero or positive");
        }
    }

    /** The intensity I for a unit normal whose cosine with the light is {@code nDotL}. */
    public double intensity(double nDotL) {
        double c = Math.abs(nDotL);
        double vr = 2 * c * c - 1;
        return ambient + diffuse * c + (vr > 0 ? specular * Math.pow(vr, shininess) : 0);
    }

    /** A table of (V·R)^α for V·R in [0, 1], {@code n} entries, for the inner loop. */
    float[] specularTable(int n) {
        float[] t = new float[n];
        for (int i = 0; i < n; i++) {
            t[i] = (float) Math.pow(i / (double) (n - 1), shininess);
        }
        // V·R ≤ 0 gives no highlight, whatever the shininess (0^0 would be 1)
        t[0] = 0f;
        return t;
    }
}
