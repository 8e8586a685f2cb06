package volvis.render;

import java.util.List;
import volvis.tf.ControlPoint;
import volvis.tf.TransferFunction;
import volvis.tf.TriangleWidget;
import volvis.volume.Volume;

/**
 * A slow renderer that is meant to be obviously right, to check {@link RaycastRenderer} against. It is
 * written from DESIGN.md's conventions and the papers' formulas, not from the production code: double
 * precision throughout; no lookup tables (the transfer functions are evaluated from their control points
 * and widgets, the opacity correction and the lobe by {@link Math#pow}); no empty-space skipping; its own
 * gradient by central differences in double, never quantised; its own camera, clipping and sampling.
 *
 * <p>Conventions it follows (DESIGN.md unless said otherwise):
 * <ul>
 *   <li>Camera: eye at centre + d (cos φ sin θ, sin φ, cos φ cos θ), d = R / sin 15°, R half the box
 *       diagonal, looking at the centre with +y up; pixel (x, y) of an N x N image looks through
 *       ((2(x + 0.5)/N − 1) tan 15°, (1 − 2(y + 0.5)/N) tan 15°, −1) in camera space.</li>
 *   <li>The volume is defined on [0, n − 1] voxels per axis; rays are clipped to that box shrunk by
 *       {@link RaycastRenderer#INSET} voxels on each axis longer than one voxel (the renderer's documented
 *       clipping box). Samples at t = t_start + i · step, i = 0, 1, ... while t ≤ t_far, with
 *       t_start = t_near + jitter · step · hash(x, y, seed), no jitter on a volume one voxel thick (every
 *       ray meets such a sheet in one point).</li>
 *   <li>Nearest: the voxel ⌊x + 0.5⌋ on each axis. Trilinear: the cell ⌊x⌋ (clamped to n − 2) and the
 *       weights (1 − f or f) per axis. The gradient: central differences at the voxels (one-sided at the
 *       borders, 0 on a flat axis), in value units per world unit, interpolated the same way. Cubic
 *       B-spline and Catmull-Rom: the kernels' closed forms over the 4³ voxels around the point, mirrored at
 *       the borders, the B-spline's coefficients by a tridiagonal solve; the gradient their analytic derivative.</li>
 *   <li>Compositing front to back: C += (1 − A) α' c, A += (1 − A) α', stopping once A reaches the
 *       early-termination threshold; α' = 1 − (1 − α)^step.</li>
 *   <li>2D transfer function: Levoy 1988, eq. 3 per widget, combined as 1 − Π (1 − α_n), colour
 *       Σ α_n c_n / Σ α_n.</li>
 *   <li>Shading: light at the eye, two-sided, c (k_a + k_d (w |N·L| + 1 − w)) + w k_s |N·V|^n with
 *       w = min(1, |∇f| / (fade · max |∇f|)), fade = {@link Frame#SHADING_FADE}.</li>
 *   <li>Slicer: the plane through the box centre facing the camera; MIP: the largest sample, the ray's entry
 *       and exit points among them; MinIP: the smallest; average: the trapezoid rule over those points, over
 *       the path's length. Each as grey over [min, max] (over
 *       [min − 1, max] for a constant volume), or through the 1D transfer function (the slicer weighting
 *       the colour by the opacity).</li>
 * </ul>
 * Axis-aligned grids only. The result is one linear RGB triple per pixel, unclamped and unquantised.
 */
final class ReferenceRenderer {
    private final Volume v;
    private final int nx;
    private final int ny;
    private final int nz;
    private final double[] o;
    private final double[] sp;
    private final double[] values;
    /** The voxel gradients, 3 per voxel, in double. */
    private final double[] grad;
    private final double maxGradient;

    ReferenceRenderer(Volume v) {
        this.v = v;
        this.nx = v.nx();
        this.ny = v.ny();
        this.nz = v.nz();
        this.o = v.origin();
        this.sp = v.spacing();
        float[] f = v.values();
        this.values = new double[f.length];
        for (int i = 0; i < f.length; i++) {
            values[i] = f[i];
        }
        this.grad = new double[3 * f.length];
        double mx = 0;
        for (int k = 0; k < nz; k++) {
            for (int j = 0; j < ny; j++) {
                for (int i = 0; i < nx; i++) {
                    int p = 3 * (i + nx * (j + ny * k));
                    grad[p] = diff(i, j, k, 0, nx);
                    grad[p + 1] = diff(i, j, k, 1, ny);
                    grad[p + 2] = diff(i, j, k, 2, nz);
                    mx = Math.max(mx, Math.sqrt(grad[p] * grad[p] + grad[p + 1] * grad[p + 1] + grad[p + 2] * grad[p + 2]));
                }
            }
        }
        this.maxGradient = mx;
    }

    private double voxel(int i, int j, int k) {
        return values[i + nx * (j + ny * k)];
    }

    private double diff(int i, int j, int k, int axis, int n) {
        if (n < 2) {
            return 0;
        }
        int c = axis == 0 ? i : axis == 1 ? j : k;
        int a = Math.max(0, c - 1);
        int b = Math.min(n - 1, c + 1);
        double fa = axis == 0 ? voxel(a, j, k) : axis == 1 ? voxel(i, a, k) : voxel(i, j, a);
        double fb = axis == 0 ? voxel(b, j, k) : axis == 1 ? voxel(i, b, k) : voxel(i, j, b);
        return (fb - fa) / ((b - a) * sp[axis]);
    }

    double maxGradient() {
        return maxGradient;
    }

    /** The jitter hash of DESIGN's renderer: a SplitMix-style mix of (x, y, seed), its top 53 bits over 2^53. */
    static double jitterHash(int x, int y, long seed) {
        // arithmetic modulo 2^64 (Java's long), the three inputs spread by odd 64-bit constants
        long h = seed * 0x9E3779B97F4A7C15L;
        h += (long) x * 0xBF58476D1CE4E5B9L;
        h += (long) y * 0x94D049BB133111EBL;
        h = h ^ (h >>> 31);
        h = h * 0xD6E8FEB86659FD93L;
        h = h ^ (h >>> 32);
        return (double) (h >>> 11) / (double) (1L << 53);
    }

    /** RGB per pixel (row major, y down) of a size x size image seen from (azimuth, elevation) in degrees. */
    double[][] render(TransferFunction tf, List<TriangleWidget> widgets, double azimuthDeg, double elevationDeg, int size,
                      RenderSettings s) {
        double[] ext = {(nx - 1) * sp[0], (ny - 1) * sp[1], (nz - 1) * sp[2]};
        double[] centre = {o[0] + ext[0] / 2, o[1] + ext[1] / 2, o[2] + ext[2] / 2};
        double radius = 0.5 * Math.sqrt(ext[0] * ext[0] + ext[1] * ext[1] + ext[2] * ext[2]);
        double d = radius / Math.sin(Math.toRadians(15));
        double th = Math.toRadians(azimuthDeg);
        double ph = Math.toRadians(elevationDeg);
        double[] eye = {centre[0] + d * Math.cos(ph) * Math.sin(th), centre[1] + d * Math.sin(ph),
            centre[2] + d * Math.cos(ph) * Math.cos(th)};
        double[] back = unit(eye[0] - centre[0], eye[1] - centre[1], eye[2] - centre[2]);
        // right = up × back with up = +y; up' = back × right
        double[] right = unit(back[2], 0, -back[0]);
        double[] up = {back[1] * right[2] - back[2] * right[1], back[2] * right[0] - back[0] * right[2],
            back[0] * right[1] - back[1] * right[0]};
        double tan = Math.tan(Math.toRadians(15));
        // the default: half the smallest spacing, but no less than the diagonal in 10^5 − 1 steps and a thousandth
        double least = 1.001 * Math.sqrt(ext[0] * ext[0] + ext[1] * ext[1] + ext[2] * ext[2]) / (Frame.MAX_SAMPLES_PER_RAY - 1);
        double step = s.step() > 0 ? s.step() : Math.max(0.5 * Math.min(sp[0], Math.min(sp[1], sp[2])), least);
        boolean flat = nx == 1 || ny == 1 || nz == 1;
        double jitter = flat ? 0 : s.jitter();
        double[][] out = new double[size * size][];
        for (int py = 0; py < size; py++) {
            for (int px = 0; px < size; px++) {
                double u = (2 * (px + 0.5) / size - 1) * tan;
                double w = (1 - 2 * (py + 0.5) / size) * tan;
                double[] dir = unit(u * right[0] + w * up[0] - back[0], u * right[1] + w * up[1] - back[1],
                        u * right[2] + w * up[2] - back[2]);
                double[] span = clip(eye, dir);
                double[] rgb = {0, 0, 0};
                if (span[1] >= span[0]) {
                    double tStart = span[0] + jitter * step * jitterHash(px, py, s.seed());
                    switch (s.mode()) {
                        case SLICER -> rgb = slicer(tf, s, eye, dir, span, centre, back);
                        case MIP, MINIP, AVERAGE -> rgb = oneValue(tf, s, eye, dir, span[0], span[1], tStart, step);
                        case COMPOSITE, TF2D -> rgb = composite(tf, widgets, s, eye, dir, span[1], tStart, step);
                        default -> throw new IllegalArgumentException(s.mode().toString());
                    }
                }
                out[px + size * py] = rgb;
            }
        }
        return out;
    }

    private static double[] unit(double x, double y, double z) {
        double n = Math.sqrt(x * x + y * y + z * z);
        return new double[] {x / n, y / n, z / n};
    }

    /** {t_near, t_far} of the ray in the clipping box (world units from the eye); t_far < t_near for a miss. */
    private double[] clip(double[] eye, double[] dir) {
        int[] n = {nx, ny, nz};
        double near = 0;
        double far = Double.POSITIVE_INFINITY;
        for (int a = 0; a < 3; a++) {
            double inset = n[a] > 1 ? RaycastRenderer.INSET : 0;
            double lo = o[a] + inset * sp[a];
            double hi = o[a] + (n[a] - 1 - inset) * sp[a];
            if (dir[a] == 0) {
                if (eye[a] < lo || eye[a] > hi) {
                    return new double[] {1, 0};
                }
                continue;
            }
            double t0 = (lo - eye[a]) / dir[a];
            double t1 = (hi - eye[a]) / dir[a];
            near = Math.max(near, Math.min(t0, t1));
            far = Math.min(far, Math.max(t0, t1));
        }
        return new double[] {near, far};
    }

    /** Voxel coordinates of the world point eye + t dir; exactly 0 on a flat axis (the sheet). */
    private double[] voxelAt(double[] eye, double[] dir, double t) {
        return new double[] {
            nx > 1 ? (eye[0] + t * dir[0] - o[0]) / sp[0] : 0,
            ny > 1 ? (eye[1] + t * dir[1] - o[1]) / sp[1] : 0,
            nz > 1 ? (eye[2] + t * dir[2] - o[2]) / sp[2] : 0,
        };
    }

    private boolean inside(double[] p) {
        return p[0] >= 0 && p[1] >= 0 && p[2] >= 0 && p[0] <= nx - 1 && p[1] <= ny - 1 && p[2] <= nz - 1;
    }

    /** The value at voxel coordinates p, and (if {@code g} is not null) the gradient into g; 0 outside. */
    double sample(double[] p, Interpolation in, double[] g) {
        if (g != null) {
            g[0] = 0;
            g[1] = 0;
            g[2] = 0;
        }
        if (!inside(p)) {
            return 0;
        }
        if (in == Interpolation.CUBIC_BSPLINE || in == Interpolation.CATMULL_ROM) {
            return sampleCubic(p, in == Interpolation.CUBIC_BSPLINE, g);
        }
        if (in == Interpolation.NEAREST) {
            int i = (int) Math.floor(p[0] + 0.5);
            int j = (int) Math.floor(p[1] + 0.5);
            int k = (int) Math.floor(p[2] + 0.5);
            int q = i + nx * (j + ny * k);
            if (g != null) {
                g[0] = grad[3 * q];
                g[1] = grad[3 * q + 1];
                g[2] = grad[3 * q + 2];
            }
            return values[q];
        }
        int i0 = nx > 1 ? Math.min((int) Math.floor(p[0]), nx - 2) : 0;
        int j0 = ny > 1 ? Math.min((int) Math.floor(p[1]), ny - 2) : 0;
        int k0 = nz > 1 ? Math.min((int) Math.floor(p[2]), nz - 2) : 0;
        double fx = p[0] - i0;
        double fy = p[1] - j0;
        double fz = p[2] - k0;
        double value = 0;
        for (int c = 0; c < 8; c++) {
            int di = c & 1;
            int dj = (c >> 1) & 1;
            int dk = (c >> 2) & 1;
            double weight = (di == 1 ? fx : 1 - fx) * (dj == 1 ? fy : 1 - fy) * (dk == 1 ? fz : 1 - fz);
            if (weight == 0) {
                continue;
            }
            int q = Math.min(i0 + di, nx - 1) + nx * (Math.min(j0 + dj, ny - 1) + ny * Math.min(k0 + dk, nz - 1));
            value += weight * values[q];
            if (g != null) {
                g[0] += weight * grad[3 * q];
                g[1] += weight * grad[3 * q + 1];
                g[2] += weight * grad[3 * q + 2];
            }
        }
        return value;
    }

    /** B-spline coefficients, made on first use. */
    private double[] bspline;

    /**
     * The cubic reconstruction Σ c_q K(x − q_x) K(y − q_y) K(z − q_z) over the voxels q within two of p,
     * the voxel indices mirrored about 0 and n − 1, and its analytic gradient (per world unit) into g.
     * K is Keys' kernel with a = −1/2 (Catmull-Rom) on the samples, or β³ on coefficients c that solve the
     * interpolation condition Σ c_q β³(k − q) = f_k, found by a tridiagonal solve (not by a recursive filter).
     */
    private double sampleCubic(double[] p, boolean bsplineKernel, double[] g) {
        double[] c = bsplineKernel ? bsplineCoefficients() : values;
        int[] n = {nx, ny, nz};
        int[] base = new int[3];
        for (int a = 0; a < 3; a++) {
            base[a] = n[a] > 1 ? Math.min((int) Math.floor(p[a]), n[a] - 2) : 0;
        }
        double value = 0;
        double[] d = new double[3];
        for (int dk = -1; dk <= 2; dk++) {
            for (int dj = -1; dj <= 2; dj++) {
                for (int di = -1; di <= 2; di++) {
                    int[] q = {base[0] + di, base[1] + dj, base[2] + dk};
                    double[] k = new double[3];
                    double[] dkdx = new double[3];
                    for (int a = 0; a < 3; a++) {
                        double u = p[a] - q[a];
                        k[a] = bsplineKernel ? bSpline(u) : keys(u);
                        dkdx[a] = bsplineKernel ? bSplineDerivative(u) : keysDerivative(u);
                    }
                    double cq = c[mirror(q[0], nx) + nx * (mirror(q[1], ny) + ny * mirror(q[2], nz))];
                    value += cq * k[0] * k[1] * k[2];
                    d[0] += cq * dkdx[0] * k[1] * k[2];
                    d[1] += cq * k[0] * dkdx[1] * k[2];
                    d[2] += cq * k[0] * k[1] * dkdx[2];
                }
            }
        }
        if (g != null) {
            for (int a = 0; a < 3; a++) {
                g[a] = d[a] / sp[a];
            }
        }
        return value;
    }

    private static int mirror(int i, int n) {
        if (n == 1) {
            return 0;
        }
        while (i < 0 || i > n - 1) {
            i = i < 0 ? -i : 2 * (n - 1) - i;
        }
        return i;
    }

    /** β³(u) = 2/3 − u² + |u|³/2 for |u| < 1, (2 − |u|)³/6 for |u| < 2. */
    private static double bSpline(double u) {
        double a = Math.abs(u);
        return a < 1 ? 2.0 / 3 - a * a + a * a * a / 2 : a < 2 ? (2 - a) * (2 - a) * (2 - a) / 6 : 0;
    }

    private static double bSplineDerivative(double u) {
        double a = Math.abs(u);
        double d = a < 1 ? -2 * a + 1.5 * a * a : a < 2 ? -(2 - a) * (2 - a) / 2 : 0;
        return Math.signum(u) * d;
    }

    /** Keys (1981) with a = −1/2: 1.5|u|³ − 2.5u² + 1 for |u| ≤ 1, −0.5|u|³ + 2.5u² − 4|u| + 2 for |u| < 2. */
    private static double keys(double u) {
        double a = Math.abs(u);
        return a <= 1 ? 1.5 * a * a * a - 2.5 * a * a + 1 : a < 2 ? -0.5 * a * a * a + 2.5 * a * a - 4 * a + 2 : 0;
    }

    private static double keysDerivative(double u) {
        double a = Math.abs(u);
        double d = a <= 1 ? 4.5 * a * a - 5 * a : a < 2 ? -1.5 * a * a + 5 * a - 4 : 0;
        return Math.signum(u) * d;
    }

    private synchronized double[] bsplineCoefficients() {
        if (bspline == null) {
            double[] c = values.clone();
            int[] n = {nx, ny, nz};
            int[] stride = {1, nx, nx * ny};
            for (int a = 0; a < 3; a++) {
                if (n[a] < 2) {
                    continue;
                }
                for (int start = 0; start < c.length; start++) {
                    // one line per start voxel whose index along axis a is 0
                    if ((start / stride[a]) % n[a] != 0) {
                        continue;
                    }
                    double[] line = new double[n[a]];
                    for (int i = 0; i < n[a]; i++) {
                        line[i] = c[start + i * stride[a]];
                    }
                    solveInterpolation(line);
                    for (int i = 0; i < n[a]; i++) {
                        c[start + i * stride[a]] = line[i];
                    }
                }
            }
            bspline = c;
        }
        return bspline;
    }

    /**
     * Solves (c_{k−1} + 4 c_k + c_{k+1}) / 6 = f_k for k = 0..n−1 with c_{−1} = c_1 and c_n = c_{n−2}
     * (the mirror extension), in place, by Thomas' algorithm.
     */
    private static void solveInterpolation(double[] f) {
        int n = f.length;
        double[] lower = new double[n];
        double[] diag = new double[n];
        double[] upper = new double[n];
        for (int k = 0; k < n; k++) {
            lower[k] = 1.0 / 6;
            diag[k] = 4.0 / 6;
            upper[k] = 1.0 / 6;
        }
        upper[0] = 2.0 / 6;
        lower[n - 1] = 2.0 / 6;
        for (int k = 1; k < n; k++) {
            double m = lower[k] / diag[k - 1];
            diag[k] -= m * upper[k - 1];
            f[k] -= m * f[k - 1];
        }
        f[n - 1] /= diag[n - 1];
        for (int k = n - 2; k >= 0; k--) {
            f[k] = (f[k] - upper[k] * f[k + 1]) / diag[k];
        }
    }

    /** The 1D transfer function at v from its control points: piecewise linear, constant beyond the ends. */
    static double[] classify1D(TransferFunction tf, double v) {
        List<ControlPoint> pts = tf.points();
        ControlPoint first = pts.get(0);
        ControlPoint last = pts.get(pts.size() - 1);
        if (v <= first.value()) {
            return rgba(first);
        }
        if (v >= last.value()) {
            return rgba(last);
        }
        for (int i = 1; i < pts.size(); i++) {
            ControlPoint b = pts.get(i);
            if (v <= b.value()) {
                ControlPoint a = pts.get(i - 1);
                double[] ca = rgba(a);
                double[] cb = rgba(b);
                double span = b.value() - a.value();
                double f = span > 0 ? (v - a.value()) / span : 1;
                double[] out = new double[4];
                for (int c = 0; c < 4; c++) {
                    out[c] = ca[c] + f * (cb[c] - ca[c]);
                }
                return out;
            }
        }
        return rgba(last);
    }

    private static double[] rgba(ControlPoint p) {
        return new double[] {p.color().r(), p.color().g(), p.color().b(), p.color().a()};
    }

    /** Levoy 1988, eq. 3, for each widget, combined: {r, g, b, α}. */
    static double[] classify2D(List<TriangleWidget> widgets, double f, double gm) {
        double transparency = 1;
        double sr = 0;
        double sg = 0;
        double sb = 0;
        double sa = 0;
        for (TriangleWidget w : widgets) {
            double d = Math.abs(w.baseIntensity() - f);
            double a;
            if (gm == 0) {
                a = d == 0 ? w.opacity() : 0;
            } else {
                a = d <= w.radius() * gm ? w.opacity() * (1 - d / (w.radius() * gm)) : 0;
            }
            transparency *= 1 - a;
            sr += a * w.r();
            sg += a * w.g();
            sb += a * w.b();
            sa += a;
        }
        if (sa == 0) {
            return new double[] {0, 0, 0, 0};
        }
        return new double[] {sr / sa, sg / sa, sb / sa, 1 - transparency};
    }

    /**
     * The grey of {@code value} in the frame's window: which values the window spans is a choice of the data's values
     * (ColourMapTest tests it), not of the rays, so the reference takes the renderer's; the mapping and its clamp are its own.
     */
    private double grey(double value, RenderSettings s) {
        float[] w = ColourMap.window(v, s);
        double lo = w[0];
        double hi = w[1];
        double g = (value - lo) / (hi - lo);
        return Math.max(0, Math.min(1, g));
    }

    private double[] slicer(TransferFunction tf, RenderSettings s, double[] eye, double[] dir, double[] span,
                            double[] centre, double[] back) {
        double cos = -(dir[0] * back[0] + dir[1] * back[1] + dir[2] * back[2]);
        if (cos <= 0) {
            return new double[] {0, 0, 0};
        }
        double dist = -((centre[0] - eye[0]) * back[0] + (centre[1] - eye[1]) * back[1] + (centre[2] - eye[2]) * back[2]);
        double t = dist / cos;
        double tol = 1e-9 * (span[1] + 1);
        if (t < span[0] - tol || t > span[1] + tol) {
            return new double[] {0, 0, 0};
        }
        double[] p = voxelAt(eye, dir, t);
        p[0] = Math.max(0, Math.min(nx - 1, p[0]));
        p[1] = Math.max(0, Math.min(ny - 1, p[1]));
        p[2] = Math.max(0, Math.min(nz - 1, p[2]));
        double value = sample(p, s.interpolation(), null);
        if (s.colourMap() == ColourMap.TRANSFER_FUNCTION) {
            double[] c = classify1D(tf, value);
            return new double[] {c[3] * c[0], c[3] * c[1], c[3] * c[2]};
        }
        double g = grey(value, s);
        return new double[] {g, g, g};
    }

    /**
     * MIP, MinIP or the average: one value from all samples of the ray and its entry and exit points, as grey or in
     * the transfer function's colour; the average by the trapezoid rule over those points, divided by the path's length.
     */
    private double[] oneValue(TransferFunction tf, RenderSettings s, double[] eye, double[] dir, double tNear, double tFar,
                              double tStart, double step) {
        java.util.List<double[]> points = new java.util.ArrayList<>();
        points.add(new double[] {tNear, sample(voxelAt(eye, dir, tNear), s.interpolation(), null)});
        int count = 0;
        double sum = 0;
        for (double t = tStart, i = 0; t <= tFar; i++, t = tStart + i * step) {
            double v = sample(voxelAt(eye, dir, t), s.interpolation(), null);
            points.add(new double[] {t, v});
            sum += v;
            count++;
        }
        points.add(new double[] {tFar, sample(voxelAt(eye, dir, tFar), s.interpolation(), null)});
        double max = Double.NEGATIVE_INFINITY;
        double min = Double.POSITIVE_INFINITY;
        double integral = 0;
        for (int k = 0; k < points.size(); k++) {
            max = Math.max(max, points.get(k)[1]);
            min = Math.min(min, points.get(k)[1]);
            if (k > 0) {
                integral += (points.get(k)[0] - points.get(k - 1)[0]) * 0.5 * (points.get(k)[1] + points.get(k - 1)[1]);
            }
        }
        double average = tFar > tNear ? integral / (tFar - tNear) : count > 0 ? sum / count : max;
        double value = switch (s.mode()) {
            case MIP -> max;
            case MINIP -> min;
            case AVERAGE -> average;
            default -> throw new IllegalArgumentException(s.mode().toString());
        };
        if (s.colourMap() == ColourMap.TRANSFER_FUNCTION) {
            double[] c = classify1D(tf, value);
            return new double[] {c[0], c[1], c[2]};
        }
        double g = grey(value, s);
        return new double[] {g, g, g};
    }

    private double[] composite(TransferFunction tf, List<TriangleWidget> widgets, RenderSettings s, double[] eye,
                               double[] dir, double tFar, double tStart, double step) {
        boolean twoD = s.mode() == RenderMode.TF2D;
        Interpolation filter = s.interpolation();
        Phong ph = s.phong();
        double[] g = new double[3];
        double cr = 0;
        double cg = 0;
        double cb = 0;
        double acc = 0;
        for (double t = tStart, i = 0; t <= tFar; i++, t = tStart + i * step) {
            double value = sample(voxelAt(eye, dir, t), filter, g);
            double gm = Math.sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
            double[] c = twoD ? classify2D(widgets, value, gm) : classify1D(tf, value);
            double alpha = 1 - Math.pow(1 - c[3], step);
            if (!(alpha > 0)) {
                continue;
            }
            double r = c[0];
            double gr = c[1];
            double b = c[2];
            if (s.shading()) {
                // L = V = −dir; two-sided: |N·L|, and H = V so the lobe is |N·V|^n
                double nl = gm > 0 ? Math.abs(g[0] * dir[0] + g[1] * dir[1] + g[2] * dir[2]) / gm : 0;
                double w = maxGradient > 0 ? Math.min(1, gm / (Frame.SHADING_FADE * maxGradient)) : 0;
                double diffuse = ph.ambient() + ph.diffuse() * (w * nl + 1 - w);
                double specular = nl > 0 ? w * ph.specular() * Math.pow(nl, ph.shininess()) : 0;
                r = r * diffuse + specular;
                gr = gr * diffuse + specular;
                b = b * diffuse + specular;
            }
            double weight = (1 - acc) * alpha;
            cr += weight * r;
            cg += weight * gr;
            cb += weight * b;
            acc += weight;
            if (acc >= s.earlyTermination()) {
                break;
            }
        }
        return new double[] {cr, cg, cb};
    }
}
