package volvis.bench;

import java.nio.file.Path;
import java.util.Locale;
import volvis.io.Dataset;
import volvis.io.LoadProgress;
import volvis.io.VolumeIO;
import volvis.render.Camera;
import volvis.render.RaycastRenderer;
import volvis.render.RenderSettings;
import volvis.render.Scene;
import volvis.tf.DefaultTransferFunctions;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.volume.GradientVolume;
import volvis.volume.JointHistogram;
import volvis.volume.Volume;

/**
 * Not a test: the loading table of docs/PERFORMANCE.md. Times each stage the window goes through
 * until a volume is viewable (read, histogram, block bounds, the first frame, unshaded, 512 x 512)
 * and then shaded (gradient, joint histogram, a shaded frame), on all cores, the median of a few
 * rounds after one warm-up.
 *
 * <pre>
 * mvn -q -B -o package -DskipTests &amp;&amp; mvn -q -B -o test-compile
 * java -Xmx6g -cp target/classes:target/test-classes:$(ls target/lib/*.jar | tr '\n' :) volvis.bench.LoadBench FILE [ROUNDS]
 * </pre>
 */
public final class LoadBench {
    private LoadBench() {
    }

    public static void main(String[] args) throws Exception {
        Path file = Path.of(args[0]);
        int rounds = args.length > 1 ? Integer.parseInt(args[1]) : 3;
        String[] names = {"read", "histogram", "block bounds", "first frame, unshaded", "gradient", "joint histogram",
            "shaded frame"};
        double[][] ms = new double[rounds][names.length];
        for (int r = -1; r < rounds; r++) {
            double[] t = new double[names.length];
            long a = System.nanoTime();
            Dataset d = VolumeIO.open(file);
            Volume v = d.read(d.defaultField(), 0, LoadProgress.NONE);
            long b = System.nanoTime();
            v.histogram();
            long c = System.nanoTime();
            v.blockBounds();
            long e = System.nanoTime();
            // the window's first frame: compositing with the data's default, unshaded, at 512 x 512
            TransferFunction tf = DefaultTransferFunctions.forVolume(v, v.histogram(), TransferFunction.unitDistance(v));
            Camera cam = Camera.resetFor(v, 30, 20, 1.0);
            RenderSettings plain = RenderSettings.builder().jitter(1).build();
            try (RaycastRenderer renderer = new RaycastRenderer()) {
                renderer.render(new Scene(v, null, tf, new TransferFunction2D(java.util.List.of())), cam, 512, 512, plain);
                long e2 = System.nanoTime();
                GradientVolume g = GradientVolume.of(v);
                long f = System.nanoTime();
                JointHistogram.of(g, 256, 128);
                long h = System.nanoTime();
                renderer.render(new Scene(v, g, tf, new TransferFunction2D(java.util.List.of())), cam, 512, 512,
                        plain.toBuilder().shading(true).build());
                long i = System.nanoTime();
                t[0] = (b - a) / 1e6;
                t[1] = (c - b) / 1e6;
                t[2] = (e - c) / 1e6;
                t[3] = (e2 - e) / 1e6;
                t[4] = (f - e2) / 1e6;
                t[5] = (h - f) / 1e6;
                t[6] = (i - h) / 1e6;
            }
            if (r >= 0) {
                ms[r] = t;
            }
            if (r == rounds - 1) {
                System.out.printf(Locale.ROOT, "%s %d x %d x %d, %d cores%n", file.getFileName(), v.nx(), v.ny(), v.nz(),
                        Runtime.getRuntime().availableProcessors());
            }
        }
        double total = 0;
        for (int s = 0; s < names.length; s++) {
            double[] col = new double[rounds];
            for (int r = 0; r < rounds; r++) {
                col[r] = ms[r][s];
            }
            java.util.Arrays.sort(col);
            total += col[rounds / 2];
            System.out.printf(Locale.ROOT, "%-22s %8.0f ms%n", names[s], col[rounds / 2]);
            if (s == 3) {
                System.out.printf(Locale.ROOT, "%-22s %8.0f ms (sum of the medians so far: the window shows it)%n", "viewable", total);
            }
        }
        System.out.printf(Locale.ROOT, "%-22s %8.0f ms (sum of the medians: shaded on screen)%n", "total", total);
    }
}
