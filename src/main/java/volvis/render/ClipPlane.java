package volvis.render;

/**
 * One free clipping plane: the part of the volume where n · (p − c) ≤ d is kept, with n the unit
 * normal (nx, ny, nz) (given any length, normalised here), p a position and c the centre of the volume's
 * box, both in world units along the grid's axes (the world itself for a grid without a rotation), and
 * d a signed distance in world units. So {@code (1, 0, 0, 0)} keeps the half towards −x, and d = the box's
 * half-diagonal keeps everything. Applied in every mode when {@code enabled}.
 */
public record ClipPlane(boolean enabled, double nx, double ny, double nz, double d) {
    /** No clipping. */
    public static final ClipPlane NONE = new ClipPlane(false, 1, 0, 0, 0);

    public ClipPlane {
        double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
        if (!(len > 0) || Double.isInfinite(len)) {
            throw new IllegalArgumentException("the clipping plane's normal must be a finite non-zero vector: " + nx + ", " + ny + ", " + nz);
        }
        if (!Double.isFinite(d)) {
            throw new IllegalArgumentException("the clipping plane's offset must be a finite number: " + d);
        }
        nx /= len;
        ny /= len;
        nz /= len;
    }

    /** This plane on or off. */
    public ClipPlane withEnabled(boolean on) {
        return new ClipPlane(on, nx, ny, nz, d);
    }
}
