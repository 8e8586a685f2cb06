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

    static Scene scene(Volume v, TransferFunction tf, boolean withGradient) {
        GradientVolume g = withGradient ? GradientVolume.of(v) : null;
        TransferFunction2D t2 = g != null ? TransferFunction2D.defaultFor(g) : new TransferFunction2D(List.of());
        return new Scene(v, g, tf, t2);
    }
}
