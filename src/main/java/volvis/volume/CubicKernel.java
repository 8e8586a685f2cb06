package volvis.volume;

/**
 * A cubic reconstruction kernel with a support of four voxels, written as the four weights of the
 * voxels at offsets −1, 0, 1, 2 from the cell's low corner, for a fractional position t ∈ [0, 1]:
 * w_i(t) = m_i0 + m_i1 t + m_i2 t² + m_i3 t³ (the kernel's matrix, rows i = 0..3), and their
 * derivatives w_i'(t) = m_i1 + 2 m_i2 t + 3 m_i3 t². Both kernels sum to one for every t (partition of
 * unity), and so their derivative weights sum to zero.
 *
 * <ul>
 *   <li>{@link #B_SPLINE}: the uniform cubic B-spline β³, w = ((1−t)³, 3t³ − 6t² + 4, −3t³ + 3t² + 3t + 1, t³) / 6.
 *       Non-negative, C² and approximating: applied to the samples it smooths; applied to the coefficients of
 *       Unser's prefilter ({@link TricubicVolume}) it interpolates and reproduces cubics (approximation order 4).</li>
 *   <li>{@link #CATMULL_ROM}: Keys' cubic convolution with a = −1/2 (Catmull and Rom 1974; Keys 1981),
 *       w = (−t + 2t² − t³, 2 − 5t² + 3t³, t + 4t² − 3t³, −t² + t³) / 2. Interpolating, C¹, with negative
 *       lobes (it overshoots the samples' range); reproduces polynomials up to degree 2, not cubics.</li>
 * </ul>
 *
 * <p>The constants beside each kernel bound its overshoot, for exact empty-space skipping: with
 * S = max_t Σ|w_i(t)| a tensor-product sample lies within S³ half-ranges of its footprint's mid-range,
 * and with P = max_t Σ max(w_i'(t), 0) a derivative along one axis is at most P S² times the
 * footprint's range (the derivative weights sum to zero, so P is also the sum of the negative ones).
 */
public enum CubicKernel {
    B_SPLINE(new double[] {
            1 / 6.0, -3 / 6.0, 3 / 6.0, -1 / 6.0,
            4 / 6.0, 0, -6 / 6.0, 3 / 6.0,
            1 / 6.0, 3 / 6.0, 3 / 6.0, -3 / 6.0,
            0, 0, 0, 1 / 6.0}, 1.0, 0.75),
    CATMULL_ROM(new double[] {
            0, -0.5, 1, -0.5,
            1, 0, -2.5, 1.5,
            0, 0.5, 2, -1.5,
            0, 0, -0.5, 0.5}, 1.25, 1.5);

    /** m_ij, row major: row i is the weight of the voxel at offset i − 1. */
    private final double[] matrix;
    /** max_t Σ|w_i(t)| (1 for a non-negative kernel; 1.25 for Catmull-Rom, at t = 1/2). */
    final double absoluteSum;
    /** max_t Σ max(w_i'(t), 0) (3/4 for β³ and 3/2 for Catmull-Rom, both at t = 1/2). */
    final double positiveDerivativeSum;

    CubicKernel(double[] matrix, double absoluteSum, double positiveDerivativeSum) {
        this.matrix = matrix;
        this.absoluteSum = absoluteSum;
        this.positiveDerivativeSum = positiveDerivativeSum;
    }

    /** The matrix m_ij as floats, row major, for the sampler's inner loop. */
    float[] matrix() {
        float[] m = new float[16];
        for (int i = 0; i < 16; i++) {
            m[i] = (float) matrix[i];
        }
        return m;
    }

    /** w_i(t), in double, for tests and for building other structures; i = 0..3 for offsets −1..2. */
    public double weight(int i, double t) {
        return matrix[4 * i] + t * (matrix[4 * i + 1] + t * (matrix[4 * i + 2] + t * matrix[4 * i + 3]));
    }

    /** w_i'(t), in double. */
    public double derivativeWeight(int i, double t) {
        return matrix[4 * i + 1] + t * (2 * matrix[4 * i + 2] + t * 3 * matrix[4 * i + 3]);
    }
}
