package volvis.render;

import java.util.List;
import volvis.tf.ControlPoint;
import volvis.tf.TFColor;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.volume.DataType;
import volvis.volume.GradientVolume;
import volvis.volume.Volume;

final class RenderTestSupport {
    private RenderTestSupport() {
    }

    static Volume constant(int n, float value) {
        float[] v = new float[n * n * n];
        java.util.Arrays.fill(v, value);
        return new Volume("c", DataType.FLOAT, new int[] {n, n, n}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, v);
    }

    /** A transfer function that is the same colour and opacity for every value. */
    static TransferFunction flat(double r, double g, double b, double a) {
        return new TransferFunction(List.of(new ControlPoint(0, new TFColor(r, g, b, a)), new ControlPoint(1000, new TFColor(r, g, b, a))));
    }

    /**
     * The direction matrix (row-major, columns the grid axes in world space) of a grid turned 30 degrees about z and
     * then tilted 20 degrees about x: every axis oblique, as files with direction matrices give.
     */
    static double[] obliqueDirection() {
        return volvis.TestMatrices.times(volvis.TestMatrices.rotationX(20), volvis.TestMatrices.rotationZ(30));
    }

    static Scene scene(Volume v, TransferFunction tf, boolean withGradient) {
        GradientVolume g = withGradient ? GradientVolume.of(v) : null;
        TransferFunction2D t2 = g != null ? TransferFunction2D.defaultFor(g) : new TransferFunction2D(List.of());
        return new Scene(v, g, tf, t2);
    }

    /**
     * The world distances {tNear, tFar} at which the ray from {@code eye} along unit {@code dir} enters
     * and leaves the volume's box, computed in world space independently of the renderer; tFar < tNear
     * for a miss.
     */
    static double[] clip(Volume v, double[] eye, double[] dir) {
        return clip(v, eye, dir, 0);
    }

    /** As {@link #clip(Volume, double[], double[])}, for the box shrunk by {@code inset} voxels on each side. */
    static double[] clip(Volume v, double[] eye, double[] dir, double inset) {
        double[] lo = v.origin();
        double[] e = v.extent();
        double[] s = v.spacing();
        double tNear = 0;
        double tFar = Double.POSITIVE_INFINITY;
        for (int a = 0; a < 3; a++) {
            double t0 = (lo[a] + inset * s[a] - eye[a]) / dir[a];
            double t1 = (lo[a] + e[a] - inset * s[a] - eye[a]) / dir[a];
            tNear = Math.max(tNear, Math.min(t0, t1));
            tFar = Math.min(tFar, Math.max(t0, t1));
        }
        return new double[] {tNear, tFar};
    }

    /** The world interval {tNear, tFar} in which eye + t dir lies in the box [lo, hi] (world), tFar < tNear for a miss. */
    static double[] slab(double[] eye, double[] dir, double[] lo, double[] hi) {
        double tn = 0;
        double tf = Double.POSITIVE_INFINITY;
        for (int a = 0; a < 3; a++) {
            double t0 = (lo[a] - eye[a]) / dir[a];
            double t1 = (hi[a] - eye[a]) / dir[a];
            tn = Math.max(tn, Math.min(t0, t1));
            tf = Math.min(tf, Math.max(t0, t1));
        }
        return new double[] {tn, tf};
    }
}
