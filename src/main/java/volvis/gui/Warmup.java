package volvis.gui;

import java.util.List;
import volvis.render.Camera;
import volvis.render.RaycastRenderer;
import volvis.render.RenderMode;
import volvis.render.RenderSettings;
import volvis.render.Scene;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.volume.GradientVolume;
import volvis.volume.Phantoms;
import volvis.volume.Volume;

/**
 * Renders a few small frames on one background thread while a file given at start-up is read, so
 * that the JIT has compiled the ray loops before the file's first frame: in a fresh JVM that first
 * frame otherwise runs interpreted for its first second or two (a 512³ volume's first frame took
 * 2.1 s cold). Reading and decoding take one core; this takes the other, and stops after its frames.
 */
final class Warmup {
    private Warmup() {
    }

    static void start() {
        Thread t = new Thread(Warmup::run, "volvis-warmup");
        t.setDaemon(true);
        t.setPriority(Thread.MIN_PRIORITY);
        t.start();
    }

    private static void run() {
        Volume v = Phantoms.sheppLoganHead(48);
        GradientVolume g = GradientVolume.of(v);
        Scene scene = new Scene(v, g, TransferFunction.defaultFor(v), TransferFunction2D.defaultFor(g));
        List<RenderSettings> settings = List.of(
                RenderSettings.builder().shading(true).jitter(1).build(),
                RenderSettings.builder().jitter(1).build(),
                RenderSettings.builder().mode(RenderMode.MIP).build(),
                RenderSettings.builder().shading(true).jitter(1).interactive(true).jump(3).build(),
                // the 2D function's loop and its cells' masks, which its first full frame of a file would otherwise build cold
                RenderSettings.builder().mode(RenderMode.TF2D).shading(true).build());
        try (RaycastRenderer r = new RaycastRenderer(1)) {
            for (int round = 0; round < 3; round++) {
                for (RenderSettings s : settings) {
                    try {
                        r.render(scene, Camera.resetFor(v, 30 + 40 * round, 20, 1), 160, 160, s);
                    } catch (RuntimeException e) {
                        // a warm-up is a guess; the real frames report their own faults, and the other frames still run
                    }
                }
            }
        }
    }
}
