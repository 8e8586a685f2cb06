package volvis.bench;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import volvis.io.AvsReader;
import volvis.io.LoadProgress;
import volvis.render.Camera;
import volvis.render.RaycastRenderer;
import volvis.render.RenderMode;
import volvis.render.RenderSettings;
import volvis.render.Scene;
import volvis.tf.ControlPoint;
import volvis.tf.TFColor;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.tf.TriangleWidget;
import volvis.volume.GradientVolume;
import volvis.volume.Volume;

/**
 * Not a test: what a transfer-function edit adds to a frame (docs/PERFORMANCE.md, "In the window"). While the
 * user drags a control point of the 1D editor or a widget of the 2D one, every interactive frame has a new
 * function, so the renderer classifies the blocks again before it traces. This renders interactive frames
 * (512², k = 4, step 0.5, turning about the volume as {@code bench} does) twice: with the data's default function
 * throughout, and with the function edited a little before each frame (the top control point's opacity, or the
 * widget's intensity); it prints both medians and their difference, the edit's own cost. With {@code full}, the frames
 * are full-quality ones instead (k = 1, and for the 2D function its cells' masks built too), as when a drag ends.
 *
 * <pre>
 * mvn -q -B -o package -DskipTests &amp;&amp; mvn -q -B -o test-compile
 * java -Xmx6g -cp target/classes:target/test-classes:$(ls target/lib/*.jar | tr '\n' :) volvis.bench.EditBench FILE.fld [composite|tf2d] [FRAMES] [full]
 * </pre>
 */
public final class EditBench {
    private static final int SIZE = 512;
    private static final int JUMP = 4;

    private EditBench() {
    }

    public static void main(String[] args) throws Exception {
        Volume v = AvsReader.read(Path.of(args[0]), LoadProgress.NONE);
        boolean twoD = args.length > 1 && args[1].equals("tf2d");
        int frames = args.length > 2 ? Integer.parseInt(args[2]) : 36;
        // "full": full-quality frames (k = 1), as the one the window renders when a drag ends
        boolean full = args.length > 3 && args[3].equals("full");
        GradientVolume g = GradientVolume.of(v);
        TransferFunction tf = TransferFunction.defaultFor(v);
        TransferFunction2D tf2d = TransferFunction2D.defaultFor(g);
        RenderSettings s = RenderSettings.builder().mode(twoD ? RenderMode.TF2D : RenderMode.COMPOSITE).shading(true).step(0.5)
                .interactive(!full).jump(JUMP).build();
        try (RaycastRenderer r = new RaycastRenderer()) {
            // rounds of each, alternated, the first one a warm-up for the JIT
            double[] still = null;
            double[] edited = null;
            for (int round = 0; round < 3; round++) {
                still = run(r, v, g, tf, tf2d, s, frames, false, twoD);
                edited = run(r, v, g, tf, tf2d, s, frames, true, twoD);
            }
            System.out.printf(Locale.ROOT, "%s %s, %d^2, k = %d: unchanged function %.1f ms, edited each frame %.1f ms, the edit %.1f ms%n",
                    Path.of(args[0]).getFileName(), twoD ? "tf2d" : "composite", SIZE, full ? 1 : JUMP, median(still), median(edited),
                    median(edited) - median(still));
        }
    }

    private static double[] run(RaycastRenderer r, Volume v, GradientVolume g, TransferFunction tf, TransferFunction2D tf2d,
            RenderSettings s, int frames, boolean edit, boolean twoD) {
        double[] ms = new double[frames];
        for (int k = 0; k < frames; k++) {
            // a tiny change that keeps the picture but makes the function new, as one step of a drag does
            double f = edit ? 1 - 0.002 * (k % 2 + 1) : 1;
            Scene scene = new Scene(v, g, twoD ? tf : scaledTop(tf, f), twoD ? shifted(tf2d, edit ? k % 2 + 1 : 0) : tf2d);
            ms[k] = r.render(scene, Camera.resetFor(v, (k + 1) * 360.0 / frames, 20, 1), SIZE, SIZE, s).millis();
        }
        return ms;
    }

    /** {@code tf} with its most opaque point's opacity times {@code f} (the same function for f = 1). */
    private static TransferFunction scaledTop(TransferFunction tf, double f) {
        if (f == 1) {
            return tf;
        }
        List<ControlPoint> pts = new ArrayList<>(tf.points());
        int top = 0;
        for (int i = 1; i < pts.size(); i++) {
            top = pts.get(i).color().a() > pts.get(top).color().a() ? i : top;
        }
        ControlPoint p = pts.get(top);
        TFColor c = p.color();
        pts.set(top, new ControlPoint(p.value(), new TFColor(c.r(), c.g(), c.b(), c.a() * f)));
        return new TransferFunction(pts, tf.name());
    }

    /** {@code tf2d} with its first widget moved by {@code steps} thousandths of its radius (the same for 0). */
    private static TransferFunction2D shifted(TransferFunction2D tf2d, int steps) {
        if (steps == 0) {
            return tf2d;
        }
        TriangleWidget w = tf2d.widget(0);
        List<TriangleWidget> ws = new ArrayList<>(tf2d.widgets());
        ws.set(0, new TriangleWidget(w.baseIntensity() + 0.001 * steps * w.radius(), w.radius(), w.opacity(), w.r(), w.g(), w.b()));
        return new TransferFunction2D(ws);
    }

    private static double median(double[] ms) {
        double[] sorted = ms.clone();
        Arrays.sort(sorted);
        return sorted[sorted.length / 2];
    }
}
