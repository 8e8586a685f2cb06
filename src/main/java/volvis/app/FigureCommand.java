package volvis.app;

import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import volvis.io.Png;
import volvis.render.Camera;
import volvis.render.RaycastRenderer;
import volvis.render.RenderMode;
import volvis.render.RenderResult;
import volvis.render.RenderSettings;
import volvis.render.Scene;

@Command(name = "figure", description = "A labelled grid of images: one row per file, one column per mode.")
final class FigureCommand implements Callable<Integer> {
    @Parameters(arity = "1..*", paramLabel = "FILE", description = "Volume files, one row each.")
    List<Path> files;

    @Option(names = "--modes", split = ",", defaultValue = "slicer,mip,composite,tf2d", description = "Columns (default: ${DEFAULT-VALUE}).")
    List<String> modes;

    @Option(names = "--out", required = true, paramLabel = "PNG")
    Path out;

    @Option(names = "--size", defaultValue = "256", description = "Size of each image (default: ${DEFAULT-VALUE}).")
    int size;

    @Option(names = "--tf", paramLabel = "PRESET.json", split = ",", description = "1D transfer functions, one per file in order (or one for all); - for the default.")
    List<Path> tfs;

    @Option(names = "--tf2d", paramLabel = "WIDGETS.json", split = ",", description = "2D transfer functions, one per file in order (or one for all); - for the default.")
    List<Path> tf2ds;

    @Option(names = "--shading", description = "Phong shading in the composite and 2D columns.")
    boolean shading;

    @Option(names = "--field", description = "Field to render in every row (default: each file's first).")
    String field;

    @Option(names = "--time", defaultValue = "0", description = "Time step, from 0 (default: ${DEFAULT-VALUE}).")
    int time;

    @Option(names = "--azimuth", defaultValue = "0")
    double azimuth;

    @Option(names = "--elevation", defaultValue = "0")
    double elevation;

    @Option(names = "--jitter", defaultValue = "1", description = "Jitter fraction (default: ${DEFAULT-VALUE}).")
    double jitter;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        List<RenderMode> cols = new ArrayList<>();
        try {
            for (String m : modes) {
                cols.add(RenderMode.fromLabel(m.trim()));
            }
            if (size < 16 || size > 4096) {
                throw new IllegalArgumentException("--size must lie in 16..4096: " + size);
            }
            checkCount("--tf", tfs);
            checkCount("--tf2d", tf2ds);
        } catch (IllegalArgumentException e) {
            spec.commandLine().getErr().println("volvis: " + e.getMessage());
            return 2;
        }
        int label = Math.max(18, size / 12);
        int rowLabel = label * 8;
        BufferedImage grid = new BufferedImage(rowLabel + cols.size() * size, label + files.size() * size, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = grid.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(new Color(0x18, 0x18, 0x1c));
        g.fillRect(0, 0, grid.getWidth(), grid.getHeight());
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, (int) (label * 0.6)));
        g.setColor(Color.WHITE);
        FontMetrics fm = g.getFontMetrics();
        for (int c = 0; c < cols.size(); c++) {
            String text = cols.get(c).label() + (shading && (cols.get(c) == RenderMode.COMPOSITE || cols.get(c) == RenderMode.TF2D) ? " + shading" : "");
            g.drawString(text, rowLabel + c * size + (size - fm.stringWidth(text)) / 2, label - fm.getDescent() - 2);
        }
        try (RaycastRenderer renderer = new RaycastRenderer()) {
            for (int r = 0; r < files.size(); r++) {
                Path f = files.get(r);
                RenderSettings base = RenderSettings.defaults().withJitter(jitter);
                RenderSettings needs = base.withMode(RenderMode.TF2D);
                Scene scene = RenderOptions.loadScene(f, field, time, pick(tfs, r), pick(tf2ds, r), cols.contains(RenderMode.TF2D) || shading ? needs : base);
                String name = f.getFileName().toString();
                g.setColor(Color.WHITE);
                g.drawString(name, 6, label + r * size + size / 2);
                for (int c = 0; c < cols.size(); c++) {
                    RenderMode m = cols.get(c);
                    RenderSettings s = base.withMode(m).withShading(shading && (m == RenderMode.COMPOSITE || m == RenderMode.TF2D));
                    RenderResult img = renderer.render(scene, Camera.resetFor(scene.volume(), azimuth, elevation, 1), size, size, s);
                    g.drawImage(Png.image(img), rowLabel + c * size, label + r * size, null);
                }
            }
        }
        g.dispose();
        Png.write(grid, out);
        spec.commandLine().getOut().printf(Locale.ROOT, "wrote %s (%d x %d: %d files x %d modes)%n", out, grid.getWidth(), grid.getHeight(),
                files.size(), cols.size());
        return 0;
    }

    private void checkCount(String option, List<Path> list) {
        if (list != null && list.size() != 1 && list.size() != files.size()) {
            throw new IllegalArgumentException(option + " needs one file, or one per volume (" + files.size() + "), not " + list.size());
        }
    }

    private static Path pick(List<Path> list, int i) {
        if (list == null) {
            return null;
        }
        Path p = list.size() == 1 ? list.get(0) : list.get(i);
        return p.toString().equals("-") ? null : p;
    }
}
