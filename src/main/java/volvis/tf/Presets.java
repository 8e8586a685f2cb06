package volvis.tf;

import java.util.ArrayList;
import java.util.List;

/**
 * Built-in 1D transfer functions, defined over the fraction of a volume's value range so that they
 * fit any volume: {@link #create} stretches them over [lo, hi].
 */
public final class Presets {
    /** Fraction of the range, r, g, b, opacity: one row per control point. */
    private record Preset(String name, double[][] points) {
    }

    private static final List<Preset> ALL = List.of(
            new Preset("Grey ramp", new double[][] {{0, 0, 0, 0, 0}, {1, 1, 1, 1, 1}}),
            new Preset("Bone", new double[][] {
                {0, 0, 0, 0, 0}, {0.3, 0.55, 0.35, 0.25, 0}, {0.45, 0.85, 0.7, 0.55, 0.1},
                {0.7, 0.95, 0.9, 0.8, 0.4}, {1, 1, 1, 1, 0.8}}),
            new Preset("Hot", new double[][] {
                {0, 0, 0, 0, 0}, {0.15, 0.4, 0, 0, 0}, {0.4, 0.9, 0.2, 0, 0.15},
                {0.7, 1, 0.8, 0.1, 0.5}, {1, 1, 1, 1, 0.9}}),
            new Preset("CT soft tissue and bone", new double[][] {
                {0, 0, 0, 0, 0}, {0.05, 0.55, 0.25, 0.15, 0}, {0.1, 0.8, 0.4, 0.3, 0.05}, {0.2, 0.85, 0.55, 0.4, 0},
                {0.35, 0.9, 0.85, 0.7, 0}, {0.5, 1, 0.95, 0.85, 0.6}, {1, 1, 1, 1, 0.9}}));

    private Presets() {
    }

    public static List<String> names() {
        List<String> n = new ArrayList<>();
        for (Preset p : ALL) {
            n.add(p.name);
        }
        return n;
    }

    /** The preset called {@code name}, stretched over [lo, hi]. */
    public static TransferFunction create(String name, double lo, double hi) {
        for (Preset p : ALL) {
            if (p.name.equals(name)) {
                List<ControlPoint> pts = new ArrayList<>();
                double span = hi > lo ? hi - lo : 1;
                for (double[] q : p.points) {
                    pts.add(new ControlPoint(lo + q[0] * span, new TFColor(q[1], q[2], q[3], q[4])));
                }
                return new TransferFunction(pts, p.name);
            }
        }
        throw new IllegalArgumentException("no built-in preset '" + name + "' (" + String.join(", ", names()) + ")");
    }
}
