package volvis.volume;

import java.util.function.LongFunction;
import java.util.stream.IntStream;

/**
 * Tricubic reconstruction of a {@link Volume}'s value and gradient with a {@link CubicKernel}:
 * f(x, y, z) = Σ_{i,j,k} c_ijk w_i(t_x) w_j(t_y) w_k(t_z) over the 4 × 4 × 4 voxels around the point
 * (offsets −1..2 from its cell's low corner, t the fractional offsets in the cell), and the gradient is
 * the analytic derivative of the same sum (∂f/∂x uses w_i'(t_x) w_j(t_y) w_k(t_z), divided by the spacing),
 * so shading sees the normal of the reconstructed surface itself, as smooth as the kernel (C² for the
 * B-spline, C¹ for Catmull-Rom), not the central-difference gradient of {@link GradientVolume}.
 *
 * <p>Coefficients c: for {@link CubicKernel#CATMULL_ROM} the samples themselves; for
 * {@link CubicKernel#B_SPLINE} the samples prefiltered by Unser's recursive filter (Unser, Aldroubi and
 * Eden 1993, "B-spline signal processing", part II; Unser 1999, "Splines: a perfect fit", box 2): per axis
 * a causal and an anticausal first-order recursion with the pole z₁ = √3 − 2 and gain 6, so that the
 * B-spline sum passes through every sample (interpolation) and reproduces cubic polynomials. The
 * prefiltered B-spline is the only B-spline offered: the plain one (β³ on the samples) blurs.
 *
 * <p>Borders: the samples are extended by mirror symmetry about the first and last voxel
 * (f(−1) = f(1), f(n) = f(n − 2)), the extension the prefilter's initial values assume. Near a
 * border the reconstruction is thus that of the mirrored signal: a polynomial is reproduced only a few
 * voxels inside (for the prefiltered B-spline the border's influence decays as |z₁|^d, 10⁻⁶ at d = 11).
 * Outside [0, n − 1] a sample and its gradient are 0, as for the other filters.
 *
 * <p>Storage: the coefficients as floats in an array padded by one voxel before and two after along
 * each axis (the mirror values written out), so the inner loop reads its 64 coefficients with no
 * branch: 4 (nx + 3)(ny + 3)(nz + 3) bytes, about the volume's own size. Built once per volume and
 * kernel ({@link Volume#tricubic}), on all cores.
 *
 * <p>Skipping bounds ({@link #blockBounds}, {@link #blockMaxGradient}) cover the four-voxel footprint
 * and the kernel's overshoot, see {@link CubicKernel}.
 */
public final class TricubicVolume {
    /** Length of the scratch array {@link #sampleWithGradient} needs. */
    public static final int WORK_LENGTH = 24;

    private final Volume volume;
    private final CubicKernel kernel;
    /** Padded coefficients: voxel (i, j, k) at (i + 1) + px ((j + 1) + py (k + 1)). */
    private final float[] c;
    private final int px;
    private final int pxy;
    private final int ixMax;
    private final int iyMax;
    private final int izMax;
    private final float xMax;
    private final float yMax;
    private final float zMax;
    private final float invSx;
    private final float invSy;
    private final float invSz;
    // the kernel's matrix: w_i(t) = mi0 + mi1 t + mi2 t² + mi3 t³
    private final float m00, m01, m02, m03;
    private final float m10, m11, m12, m13;
    private final float m20, m21, m22, m23;
    private final float m30, m31, m32, m33;
    private volatile BlockBounds blockBounds;
    private volatile float[] blockMaxGradient;

    private TricubicVolume(Volume volume, CubicKernel kernel, float[] padded) {
        this.volume = volume;
        this.kernel = kernel;
        this.c = padded;
        this.px = volume.nx() + 3;
        this.pxy = px * (volume.ny() + 3);
        this.ixMax = Math.max(0, volume.nx() - 2);
        this.iyMax = Math.max(0, volume.ny() - 2);
        this.izMax = Math.max(0, volume.nz() - 2);
        this.xMax = volume.nx() - 1;
        this.yMax = volume.ny() - 1;
        this.zMax = volume.nz() - 1;
        double[] s = volume.spacing();
        this.invSx = (float) (1 / s[0]);
        this.invSy = (float) (1 / s[1]);
        this.invSz = (float) (1 / s[2]);
        float[] m = kernel.matrix();
        m00 = m[0]; m01 = m[1]; m02 = m[2]; m03 = m[3];
        m10 = m[4]; m11 = m[5]; m12 = m[6]; m13 = m[7];
        m20 = m[8]; m21 = m[9]; m22 = m[10]; m23 = m[11];
        m30 = m[12]; m31 = m[13]; m32 = m[14]; m33 = m[15];
    }

    /**
     * Throws, before anything is allocated, if the coefficients of an nx x ny x nz volume for {@code kernel}
     * cannot be held: the padded (n + 3)³ floats, and for the B-spline a copy of the values to prefilter. The
     * heap's room is judged by {@code refusal} ({@link MemoryBudget#refusal(long)} in the product).
     */
    static void checkFits(int nx, int ny, int nz, CubicKernel kernel, LongFunction<String> refusal) {
        long padded = (long) (nx + 3) * (ny + 3) * (nz + 3);
        long voxels = (long) nx * ny * nz;
        if (padded > MemoryBudget.MAX_ARRAY_LENGTH) {
            throw new IllegalArgumentException("volume too large for tricubic filtering: " + voxels + " voxels");
        }
        long bytes = 4 * padded + (kernel == CubicKernel.B_SPLINE ? 4 * voxels : 0);
        String refused = refusal.apply(bytes);
        if (refused != null) {
            throw new NotEnoughMemoryException("tricubic filtering " + refused);
        }
    }

    /** Builds the coefficients of {@code v} for {@code kernel} (prefiltering for the B-spline), on all cores. */
    static TricubicVolume of(Volume v, CubicKernel kernel) {
        return of(v, kernel, MemoryBudget::refusal);
    }

    /** {@link #of(Volume, CubicKernel)} with the heap's room judged by {@code refusal}. */
    static TricubicVolume of(Volume v, CubicKernel kernel, LongFunction<String> refusal) {
        int nx = v.nx();
        int ny = v.ny();
        int nz = v.nz();
        checkFits(nx, ny, nz, kernel, refusal);
        float[] coefficients = v.values();
        if (kernel == CubicKernel.B_SPLINE) {
            coefficients = coefficients.clone();
            prefilter(coefficients, nx, ny, nz);
            flushTiny(coefficients, Math.max(Math.abs(v.min()), Math.abs(v.max())));
        }
        return new TricubicVolume(v, kernel, pad(coefficients, nx, ny, nz));
    }

    /**
     * Sets coefficients below 10⁻²⁰ of the volume's largest magnitude to 0. The prefilter's response decays as
     * |z₁|^d into a zero background and reaches subnormal floats some 60 voxels on, where arithmetic is
     * tens of times slower (MIP over the MNI brain's background took 50 times longer); no float sum can
     * show a term that small beside the signal, and the background becomes exact zeros again.
     */
    static void flushTiny(float[] a, float largest) {
        float tiny = largest * 1e-20f;
        IntStream.range(0, a.length).parallel().forEach(i -> {
            if (Math.abs(a[i]) < tiny) {
                a[i] = 0f;
            }
        });
    }

    /** The pole of the cubic B-spline's inverse filter, z₁ = √3 − 2 (Unser 1999, box 2). */
    static final double POLE = Math.sqrt(3) - 2;

    /** Unser's recursive prefilter along x, then y, then z, in place; each line in double. */
    static void prefilter(float[] a, int nx, int ny, int nz) {
        int nxy = nx * ny;
        prefilterAxis(a, nx, 1, ny * nz, line -> nx * line);
        prefilterAxis(a, ny, nx, nx * nz, line -> (line % nx) + nxy * (line / nx));
        prefilterAxis(a, nz, nxy, nxy, line -> line);
    }

    private static void prefilterAxis(float[] a, int n, int stride, int lines, java.util.function.IntUnaryOperator start) {
        if (n < 2) {
            return;
        }
        IntStream.range(0, lines).parallel().forEach(line -> {
            int p0 = start.applyAsInt(line);
            double[] s = new double[n];
            for (int i = 0; i < n; i++) {
                s[i] = a[p0 + i * stride];
            }
            prefilterLine(s);
            for (int i = 0; i < n; i++) {
                a[p0 + i * stride] = (float) s[i];
            }
        });
    }

    /**
     * B-spline coefficients of one line of samples {@code s} (n ≥ 2), in place, for the mirror extension:
     * with z = z₁ and the samples scaled by the gain (1 − z)(1 − 1/z) = 6,
     * c⁺(0) = Σ_k z^k s(|k| mirrored), c⁺(k) = s(k) + z c⁺(k − 1);
     * c⁻(n − 1) = z / (z² − 1) (c⁺(n − 1) + z c⁺(n − 2)), c⁻(k) = z (c⁻(k + 1) − c⁺(k)); c = c⁻.
     */
    static void prefilterLine(double[] s) {
        int n = s.length;
        double z = POLE;
        for (int i = 0; i < n; i++) {
            s[i] *= 6;
        }
        // the causal initial value: the sum over the mirrored signal, truncated where z^k < 1e-16
        int horizon = (int) Math.ceil(Math.log(1e-16) / Math.log(Math.abs(z)));
        double sum = 0;
        double zk = 1;
        for (int k = 0; k < horizon; k++) {
            sum += zk * s[mirror(k, n)];
            zk *= z;
        }
        s[0] = sum;
        for (int k = 1; k < n; k++) {
            s[k] += z * s[k - 1];
        }
        s[n - 1] = z / (z * z - 1) * (s[n - 1] + z * s[n - 2]);
        for (int k = n - 2; k >= 0; k--) {
            s[k] = z * (s[k + 1] - s[k]);
        }
    }

    /** Index i of the mirror extension (about 0 and n − 1) of a line of n samples. */
    static int mirror(int i, int n) {
        if (n == 1) {
            return 0;
        }
        int period = 2 * (n - 1);
        int m = Math.floorMod(i, period);
        return m < n ? m : period - m;
    }

    private static float[] pad(float[] a, int nx, int ny, int nz) {
        int px = nx + 3;
        int py = ny + 3;
        float[] out = new float[px * py * (nz + 3)];
        IntStream.range(0, nz + 3).parallel().forEach(pk -> {
            int k = mirror(pk - 1, nz);
            for (int pj = 0; pj < py; pj++) {
                int j = mirror(pj - 1, ny);
                int src = nx * (j + ny * k);
                int dst = px * (pj + py * pk);
                for (int pi = 0; pi < px; pi++) {
                    out[dst + pi] = a[src + mirror(pi - 1, nx)];
                }
            }
        });
        return out;
    }

    public Volume volume() {
        return volume;
    }

    public CubicKernel kernel() {
        return kernel;
    }

    /** The reconstruction's value at voxel coordinates (x, y, z); 0 outside [0, n − 1]. */
    public float sample(float x, float y, float z) {
        if (!(x >= 0 && y >= 0 && z >= 0 && x <= xMax && y <= yMax && z <= zMax)) {
            return 0f;
        }
        // the cell as the trilinear sample finds it (far faces in the last cell), branch-free clamps
        int i = Math.min((int) x, ixMax);
        int j = Math.min((int) y, iyMax);
        int k = Math.min((int) z, izMax);
        float tx = x - i;
        float ty = y - j;
        float tz = z - k;
        float x0 = m00 + tx * (m01 + tx * (m02 + tx * m03));
        float x1 = m10 + tx * (m11 + tx * (m12 + tx * m13));
        float x2 = m20 + tx * (m21 + tx * (m22 + tx * m23));
        float x3 = m30 + tx * (m31 + tx * (m32 + tx * m33));
        float y0 = m00 + ty * (m01 + ty * (m02 + ty * m03));
        float y1 = m10 + ty * (m11 + ty * (m12 + ty * m13));
        float y2 = m20 + ty * (m21 + ty * (m22 + ty * m23));
        float y3 = m30 + ty * (m31 + ty * (m32 + ty * m33));
        float z0 = m00 + tz * (m01 + tz * (m02 + tz * m03));
        float z1 = m10 + tz * (m11 + tz * (m12 + tz * m13));
        float z2 = m20 + tz * (m21 + tz * (m22 + tz * m23));
        float z3 = m30 + tz * (m31 + tz * (m32 + tz * m33));
        // padded index of voxel (i − 1, j − 1, k − 1)
        int p = i + px * (j + (volume.ny() + 3) * k);
        int s = pxy;
        return z0 * plane(p, x0, x1, x2, x3, y0, y1, y2, y3)
                + z1 * plane(p + s, x0, x1, x2, x3, y0, y1, y2, y3)
                + z2 * plane(p + 2 * s, x0, x1, x2, x3, y0, y1, y2, y3)
                + z3 * plane(p + 3 * s, x0, x1, x2, x3, y0, y1, y2, y3);
    }

    private float plane(int p, float x0, float x1, float x2, float x3, float y0, float y1, float y2, float y3) {
        int s = px;
        return y0 * row(p, x0, x1, x2, x3) + y1 * row(p + s, x0, x1, x2, x3)
                + y2 * row(p + 2 * s, x0, x1, x2, x3) + y3 * row(p + 3 * s, x0, x1, x2, x3);
    }

    private float row(int p, float x0, float x1, float x2, float x3) {
        float[] a = c;
        return x0 * a[p] + x1 * a[p + 1] + x2 * a[p + 2] + x3 * a[p + 3];
    }

    /**
     * The value at voxel coordinates (x, y, z), returned, and its analytic gradient in value units per
     * world unit, written into {@code gradient}; both 0 outside [0, n − 1]. {@code work} is scratch of
     * {@link #WORK_LENGTH} floats, one per thread.
     */
    public float sampleWithGradient(float x, float y, float z, float[] gradient, float[] work) {
        if (!(x >= 0 && y >= 0 && z >= 0 && x <= xMax && y <= yMax && z <= zMax)) {
            gradient[0] = 0f;
            gradient[1] = 0f;
            gradient[2] = 0f;
            return 0f;
        }
        int i = Math.min((int) x, ixMax);
        int j = Math.min((int) y, iyMax);
        int k = Math.min((int) z, izMax);
        // work: w(t_x) at 0..3, w(t_y) at 4..7, w(t_z) at 8..11, then their derivatives at 12..23
        weights(x - i, work, 0);
        weights(y - j, work, 4);
        weights(z - k, work, 8);
        final float[] a = c;
        final float[] w = work;
        float wx0 = w[0], wx1 = w[1], wx2 = w[2], wx3 = w[3];
        float dx0 = w[12], dx1 = w[13], dx2 = w[14], dx3 = w[15];
        float v = 0;
        float gx = 0;
        float gy = 0;
        float gz = 0;
        int p0 = i + px * (j + (volume.ny() + 3) * k);
        for (int kk = 0; kk < 4; kk++) {
            float wz = w[8 + kk];
            float dz = w[20 + kk];
            for (int jj = 0; jj < 4; jj++) {
                int p = p0 + jj * px + kk * pxy;
                float c0 = a[p];
                float c1 = a[p + 1];
                float c2 = a[p + 2];
                float c3 = a[p + 3];
                float r = wx0 * c0 + wx1 * c1 + wx2 * c2 + wx3 * c3;
                float d = dx0 * c0 + dx1 * c1 + dx2 * c2 + dx3 * c3;
                float wy = w[4 + jj];
                float wyz = wy * wz;
                v += wyz * r;
                gx += wyz * d;
                gy += w[16 + jj] * wz * r;
                gz += wy * dz * r;
            }
        }
        gradient[0] = gx * invSx;
        gradient[1] = gy * invSy;
        gradient[2] = gz * invSz;
        return v;
    }

    /** w_i(t) into dest[at + i] and w_i'(t) into dest[at + 12 + i]. */
    private void weights(float t, float[] dest, int at) {
        dest[at] = m00 + t * (m01 + t * (m02 + t * m03));
        dest[at + 1] = m10 + t * (m11 + t * (m12 + t * m13));
        dest[at + 2] = m20 + t * (m21 + t * (m22 + t * m23));
        dest[at + 3] = m30 + t * (m31 + t * (m32 + t * m33));
        dest[at + 12] = m01 + t * (2 * m02 + t * 3 * m03);
        dest[at + 13] = m11 + t * (2 * m12 + t * 3 * m13);
        dest[at + 14] = m21 + t * (2 * m22 + t * 3 * m23);
        dest[at + 15] = m31 + t * (2 * m32 + t * 3 * m33);
    }

    /**
     * Bounds on the samples of each block (the layout of {@link Volume#blockBounds}), for exact skipping:
     * over the block's cells' footprint (one coefficient before the block and two after, along each axis),
     * for the B-spline the coefficients' min and max (its weights are non-negative and sum to one, so a
     * sample is a convex combination of coefficients); for Catmull-Rom the mid-range ± S³ half-ranges
     * (S = 1.25, the largest Σ|w|). Widened for float rounding, except an all-zero footprint (its samples
     * are exactly 0). Built on first use and kept.
     */
    public BlockBounds blockBounds() {
        BlockBounds b = blockBounds;
        if (b == null) {
            synchronized (this) {
                b = blockBounds;
                if (b == null) {
                    b = computeBlockBounds();
                    blockBounds = b;
                }
            }
        }
        return b;
    }

    private BlockBounds computeBlockBounds() {
        final double spread = Math.pow(kernel.absoluteSum, 3);
        return BlockBounds.scan(volume.nx(), volume.ny(), volume.nz(), (lo, hi, b, i0, i1, j0, j1, k0, k1) -> {
            float[] r = footprintRange(i0, i1, j0, j1, k0, k1);
            double mid = 0.5 * ((double) r[0] + r[1]);
            double half = spread * 0.5 * ((double) r[1] - r[0]);
            double magnitude = Math.max(Math.abs(r[0]), Math.abs(r[1]));
            // rounding of 64 products and sums, each within an ulp of the largest term (at most S³ |c|)
            double slack = magnitude == 0 ? 0 : 128 * Math.ulp((float) (spread * magnitude));
            lo[b] = (float) Math.max(mid - half - slack, -Float.MAX_VALUE);
            hi[b] = (float) Math.min(mid + half + slack, Float.MAX_VALUE);
        });
    }

    /** {min, max} of the coefficients over the footprint of cells i0..i1, j0..j1, k0..k1: padded indices i0..i1 + 3. */
    private float[] footprintRange(int i0, int i1, int j0, int j1, int k0, int k1) {
        return BlockBounds.minMax(c, px, pxy, i0, i1 + 3, j0, j1 + 3, k0, k1 + 3);
    }

    /**
     * For each block, an upper bound of the analytic gradient's magnitude at any point of it: along axis
     * a, |∂f/∂a| ≤ P S² (max − min of the footprint's coefficients) / s_a (see {@link CubicKernel}), and
     * the magnitude at most the norm of the three. Widened for rounding. Built on first use and kept; lets
     * the 2D transfer function pass over blocks no widget can reach.
     */
    public float[] blockMaxGradient() {
        float[] g = blockMaxGradient;
        if (g == null) {
            synchronized (this) {
                g = blockMaxGradient;
                if (g == null) {
                    g = computeBlockMaxGradient();
                    blockMaxGradient = g;
                }
            }
        }
        return g;
    }

    private float[] computeBlockMaxGradient() {
        final double factor = kernel.positiveDerivativeSum * kernel.absoluteSum * kernel.absoluteSum;
        final double inv = Math.sqrt((double) invSx * invSx + (double) invSy * invSy + (double) invSz * invSz);
        final double maxInv = Math.max(invSx, Math.max(invSy, invSz));
        BlockBounds b = BlockBounds.scan(volume.nx(), volume.ny(), volume.nz(), (lo, hi, block, i0, i1, j0, j1, k0, k1) -> {
            float[] r = footprintRange(i0, i1, j0, j1, k0, k1);
            double magnitude = Math.max(Math.abs(r[0]), Math.abs(r[1]));
            double bound = factor * ((double) r[1] - r[0]) * inv;
            // rounding: the derivative sums cancel terms up to P S² |c| each
            double slack = 256 * Math.ulp((float) (factor * magnitude)) * maxInv;
            hi[block] = (float) Math.min(bound * (1 + 1e-5) + slack, Float.MAX_VALUE);
        });
        return b.upper();
    }
}
