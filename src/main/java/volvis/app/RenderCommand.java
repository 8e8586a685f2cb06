package volvis.app;

import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import volvis.io.Png;
import volvis.render.RaycastRenderer;
import volvis.render.RenderResult;
import volvis.render.RenderSettings;
import volvis.render.Scene;

@Command(name = "render", mixinStandardHelpOptions = true, version = "VolVis 0.1", description = "Render one image of a volume to a PNG file.")
final class RenderCommand implements Callable<Integer> {
    @Mixin
    RenderOptions options;

    @Option(names = "--out", required = true, paramLabel = "PNG", description = "Output PNG file.")
    Path out;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        RenderSettings s;
        try {
            s = options.settings();
            RenderOptions.checkOutIsNoInput(out, java.util.List.of(options.file));
        } catch (RenderOptions.UsageException e) {
            spec.commandLine().getErr().println("volvis: " + e.getMessage());
            return 2;
        }
        Scene scene = options.scene(s);
        options.vet(scene, s, spec.commandLine().getErr());
        options.checkImageFits();
        volvis.render.Camera camera = options.camera(scene.volume(), 0);
        options.warnIfEdgeOn(scene.volume(), s, camera, spec.commandLine().getErr());
        RenderResult r;
        try (RaycastRenderer renderer = new RaycastRenderer(options.threadCount())) {
            r = renderer.render(scene, camera, options.size, options.size, s);
        } catch (volvis.volume.NotEnoughMemoryException | OutOfMemoryError e) {
            throw options.memoryFault(e);
        }
        Png.write(volvis.io.ColourLegend.image(r, volvis.io.ColourLegend.of(scene.volume(), scene.transferFunction(), s)), out);
        spec.commandLine().getOut().printf(Locale.ROOT, "wrote %s (%d x %d, %s, %.0f ms)%n", out, r.width(), r.height(),
                s.mode().label(), r.millis());
        return 0;
    }
}
