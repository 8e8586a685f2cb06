package volvis.app;

import java.io.PrintWriter;
import java.util.Arrays;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import volvis.render.RaycastRenderer;
import volvis.render.RenderResult;
import volvis.render.RenderSettings;
import volvis.render.Scene;

@Command(name = "bench", mixinStandardHelpOptions = true, version = "VolVis 0.1", description = "Render F frames turning 360/F degrees each after W warm-up frames; print the median time.")
final class BenchCommand implements Callable<Integer> {
    @Mixin
    RenderOptions options;

    @Option(names = "--frames", defaultValue = "12", description = "Frames to time (default: ${DEFAULT-VALUE}).")
    int frames;

    @Option(names = "--warmup", defaultValue = "1", description = "Untimed frames first, turning as the timed ones do, so that the JIT has "
            + "compiled the ray loops (default: ${DEFAULT-VALUE}; 30 or so measures the steady state of a long drag).")
    int warmup;

    @Option(names = "--interactive", description = "Measure interactive mode (resolution jumps).")
    boolean interactive;

    @Option(names = "--jump", defaultValue = "3", description = "The k of interactive mode (default: ${DEFAULT-VALUE}).")
    int jump;

    /** The most frames timed or warmed up: hours of frames, and a times array that is small. */
    static final int MAX_FRAMES = 1_000_000;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        RenderSettings s;
        try {
            s = options.settings();
            if (frames < 1 || frames > MAX_FRAMES) {
                throw new RenderOptions.UsageException("--frames must lie in 1.." + MAX_FRAMES + ": " + frames);
            }
            if (warmup < 1 || warmup > MAX_FRAMES) {
                throw new RenderOptions.UsageException("--warmup must lie in 1.." + MAX_FRAMES + ": " + warmup);
            }
            if (jump < 1) {
                throw new RenderOptions.UsageException("--jump must be at least 1: " + jump);
            }
        } catch (RenderOptions.UsageException e) {
            spec.commandLine().getErr().println("volvis: " + e.getMessage());
            return 2;
        }
        s = s.toBuilder().interactive(interactive).jump(jump).build();
        Scene scene = options.scene(s);
        options.vet(scene, s, spec.commandLine().getErr());
        options.checkImageFits();
        PrintWriter out = spec.commandLine().getOut();
        double[] ms = new double[frames];
        try (RaycastRenderer renderer = new RaycastRenderer(options.threadCount())) {
            int n = options.size;
            for (int k = 0; k < warmup; k++) {
                renderer.render(scene, options.camera(scene.volume(), k * 360.0 / Math.max(frames, warmup)), n, n, s);
            }
            // the process's CPU time over the timed frames: steadier than wall time when other work shares the cores
            java.lang.management.OperatingSystemMXBean os = java.lang.management.ManagementFactory.getOperatingSystemMXBean();
            long cpu0 = os instanceof com.sun.management.OperatingSystemMXBean sun ? sun.getProcessCpuTime() : -1;
            for (int k = 0; k < frames; k++) {
                RenderResult r = renderer.render(scene, options.camera(scene.volume(), (k + 1) * 360.0 / frames), n, n, s);
                ms[k] = r.millis();
                out.printf(Locale.ROOT, "frame %d azimuth %.1f: %.1f ms%n", k + 1, (options.azimuth != null ? options.azimuth : 0) + (k + 1) * 360.0 / frames, ms[k]);
            }
            long cpu1 = os instanceof com.sun.management.OperatingSystemMXBean sun ? sun.getProcessCpuTime() : -1;
            double[] sorted = ms.clone();
            Arrays.sort(sorted);
            out.printf(Locale.ROOT, "%s %dx%dx%d size=%d mode=%s shading=%s interactive=%s%n", options.file.getFileName(),
                    scene.volume().nx(), scene.volume().ny(), scene.volume().nz(), n, s.mode().label(), s.shading(), interactive);
            if (cpu0 >= 0 && cpu1 >= 0) {
                // before the contract line, which stays last and as DESIGN.md gives it
                out.printf(Locale.ROOT, "cpu_ms_per_frame=%.1f (the process's CPU time over the timed frames)%n", (cpu1 - cpu0) / 1e6 / frames);
            }
            out.printf(Locale.ROOT, "median_ms=%.1f min_ms=%.1f frames=%d threads=%d%n", sorted[frames / 2], sorted[0],
                    frames, renderer.threads());
        } catch (volvis.volume.NotEnoughMemoryException | OutOfMemoryError e) {
            throw options.memoryFault(e);
        }
        out.flush();
        return 0;
    }
}
