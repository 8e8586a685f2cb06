package volvis.app;

import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import volvis.io.Dataset;
import volvis.io.FieldInfo;
import volvis.io.LoadProgress;
import volvis.io.PresetIO;
import volvis.io.Png;
import volvis.io.VolumeIO;
import volvis.render.Camera;
import volvis.render.RaycastRenderer;
import volvis.render.RenderMode;
import volvis.render.RenderResult;
import volvis.render.RenderSettings;
import volvis.render.Scene;
import volvis.tf.DefaultTransferFunctions;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.volume.GradientVolume;
import volvis.volume.Histogram;
import volvis.volume.JointHistogram;
import volvis.volume.Volume;

/**
 * A labelled grid of images along any two of four axes: fields, modes, times and inputs. What is on
 * neither axis is fixed by its flag. Default transfer functions are chosen per input and field from
 * the histogram over every step the grid shows, so that one function serves a whole row of times.
 */
@Command(name = "figure", mixinStandardHelpOptions = true, version = "VolVis 0.1",
        description = "A labelled grid of images: --rows and --cols each one of fields, modes, times, inputs.")
final class FigureCommand implements Callable<Integer> {
    enum Axis { FIELDS, MODES, TIMES, INPUTS }

    @Parameters(arity = "1..*", paramLabel = "INPUT", description = "Datasets (files, .pvd collections, folders of numbered files).")
    List<Path> files;

    @Option(names = "--out", required = true, paramLabel = "PNG", description = "The figure's image (PNG).")
    Path out;

    @Option(names = "--rows", defaultValue = "inputs", description = "Axis down the grid: fields, modes, times or inputs (default: ${DEFAULT-VALUE}).")
    String rows;

    @Option(names = "--cols", defaultValue = "modes", description = "Axis across the grid (default: ${DEFAULT-VALUE}).")
    String cols;

    @Option(names = "--modes", split = ",", completionCandidates = RenderMode.Labels.class,
            description = "Modes of ${COMPLETION-CANDIDATES}, composite and tf2d optionally +shading (composite+shading); the first is used when modes are"
                    + " on no axis (default: all, in this order).")
    List<String> modes;

    @picocli.CommandLine.Mixin
    SurfaceOptions surfaces = new SurfaceOptions();

    @Option(names = "--fields", split = ",", description = "Fields when fields are an axis (default: every field but VTK's masks).")
    List<String> fields;

    @Option(names = "--times", description = "Steps when times are an axis: i,j,... or all (default: all).")
    String times;

    @Option(names = "--field", description = "The field when fields are on no axis (default: each input's first).")
    String field;

    @Option(names = "--time", defaultValue = "0", description = "The step when times are on no axis (default: ${DEFAULT-VALUE}).")
    int time;

    @Option(names = "--size", defaultValue = "256", description = "Size of each image in pixels, 16 to 4096 (default: ${DEFAULT-VALUE}).")
    int size;

    @Option(names = "--tf", paramLabel = "PRESET.json[#NAME]|NAME", split = ",", description = "1D transfer functions, one per row (or one for all): a preset file, or a bundled preset's NAME; - for the default.")
    List<Path> tfs;

    @Option(names = "--tf2d", paramLabel = "WIDGETS.json", split = ",", description = "2D transfer functions, one per row (or one for all); - for the default.")
    List<Path> tf2ds;

    @Option(names = "--shading", description = "Phong shading in every cell whose mode can be lit.")
    boolean shading;

    @Option(names = "--azimuth", description = "Camera azimuth in degrees, every cell (default: 0). With neither angle given, a slicer cell faces its x, y or z plane and a 2D image is seen face on; an angle given, 0 too, turns from the reset view.")
    Double azimuth;

    @Option(names = "--elevation", description = "Camera elevation in degrees, every cell (default: 0; see --azimuth).")
    Double elevation;

    @Option(names = "--jitter", defaultValue = "1", description = "Jitter fraction (default: ${DEFAULT-VALUE}).")
    double jitter;

    @Option(names = "--colormap", paramLabel = "MAP", completionCandidates = volvis.render.ColourMap.Labels.class,
            description = "Colours of the cells whose mode maps one value per ray: ${COMPLETION-CANDIDATES} (default: grey).")
    String colourMap;

    @Option(names = "--legend", negatable = true,
            description = "A colour legend in each such cell (default: on for viridis, magma and cool-warm).")
    Boolean legend;

    @Option(names = "--window", paramLabel = "LO,HI",
            description = "The values at the colour map's two ends in every such cell (default: as render's: the slicer's from each"
                    + " cell's data, the other modes' the whole range).")
    String window;

    private volvis.render.ColourWindow colourWindow = volvis.render.ColourWindow.AUTO;

    @Option(names = "--step", defaultValue = "0", description = "Sample step in world units (default: half the smallest spacing, or the least step that renders the volume where its spacings differ by thousands of times).")
    double step;

    @Option(names = "--slice", defaultValue = "view:0.5", paramLabel = "AXIS[:POS]",
            description = "The slicer's plane, as in render: view, x, y or z, and where along it from 0 to 1 (default: ${DEFAULT-VALUE}).")
    String slice;

    @Option(names = "--threads", defaultValue = "0", description = "Render threads, 1 to 256; 0 (the default) uses all cores.")
    int threads;

    @Option(names = "--interpolation", defaultValue = "trilinear",
            description = "Reconstruction filter of every cell: nearest, trilinear, cubic-bspline or catmull-rom (default: ${DEFAULT-VALUE}).")
    String interpolation;

    @Spec
    CommandSpec spec;

    /** A mode with its shading. */
    record Look(RenderMode mode, boolean shading) {
        /** True if the cell is lit, or classified by gradient magnitude, or needs the gradient otherwise. */
        boolean needsGradient() {
            return mode.needsGradient() || shading;
        }

        String label() {
            return mode.label() + (shading ? " + shading" : "");
        }
    }

    /** What one cell shows. */
    record Cell(int input, String field, Look look, int step) {
    }

    private final List<Dataset> datasets = new ArrayList<>();

    @Override
    public Integer call() throws Exception {
        try {
            return draw();
        } catch (RenderOptions.UsageException e) {
            spec.commandLine().getErr().println("volvis: " + e.getMessage());
            return 2;
        }
    }

    private int draw() throws Exception {
        if (tfs != null) {
            // a word that names no preset is a bad argument here as in render, found before any input is opened
            tfs.stream().filter(p -> !p.toString().equals("-")).forEach(RenderOptions::checkPresetWord);
        }
        Axis rowAxis;
        Axis colAxis;
        List<Look> looks = new ArrayList<>();
        volvis.render.ColourMap map;
        try {
            map = RenderOptions.colourMap(colourMap, false);
            colourWindow = RenderOptions.parseWindow(window);
            rowAxis = axis("--rows", rows);
            colAxis = axis("--cols", cols);
            if (rowAxis == colAxis) {
                throw new IllegalArgumentException("--rows and --cols must differ (both " + rows + ")");
            }
            for (String m : modes != null ? modes : RenderMode.labels()) {
                String t = m.trim();
                boolean shaded = shading;
                if (t.endsWith("+shading")) {
                    shaded = true;
                    t = t.substring(0, t.length() - "+shading".length());
                }
                RenderMode mode = RenderMode.fromLabel(t);
                if (!t.equals(m.trim()) && !mode.shades() && !mode.alwaysLit()) {
                    throw new IllegalArgumentException("--modes: " + m.trim() + ": " + mode.label() + " is not lit; +shading is for "
                            + RenderOptions.litModes());
                }
                looks.add(new Look(mode, shaded && mode.shades()));
            }
            RenderOptions.checkSampling(step, jitter, threads);
            if (size < 16 || size > 4096) {
                throw new IllegalArgumentException("--size must lie in 16..4096: " + size);
            }
            RenderOptions.checkAngles(azimuth, elevation);
            RenderOptions.checkOutIsNoInput(out, files);
            if (files.size() > 1 && rowAxis != Axis.INPUTS && colAxis != Axis.INPUTS) {
                throw new IllegalArgumentException(files.size() + " inputs, but neither --rows nor --cols is inputs");
            }
        } catch (IllegalArgumentException | RenderOptions.UsageException e) {
            spec.commandLine().getErr().println("volvis: " + e.getMessage());
            return 2;
        }
        boolean legends = legend != null ? legend : map.legendByDefault();
        RenderSettings shape;
        try {
            shape = surfaces.apply(RenderSettings.builder()).interpolation(RenderOptions.interpolation(interpolation)).step(step)
                    .slice(RenderOptions.parseSlice(slice)).build();
        } catch (RenderOptions.UsageException e) {
            spec.commandLine().getErr().println("volvis: " + e.getMessage());
            return 2;
        }
        // an input that cannot be opened draws its error in its cells, as a cell that cannot be rendered does; the
        // layout (fields, steps) comes from the first input that opens
        for (Path f : files) {
            try {
                datasets.add(VolumeIO.open(f));
                openFailures.add(null);
            } catch (IOException e) {
                datasets.add(null);
                openFailures.add(e);
            }
        }
        Dataset layout = datasets.stream().filter(java.util.Objects::nonNull).findFirst().orElse(null);
        if (layout == null) {
            // none opened: the first input's fault, as a figure of it alone says it
            throw openFailures.get(0);
        }
        layoutInput = datasets.indexOf(layout);
        List<String> fieldList = fields != null ? fields : layout.fields().stream()
                .filter(fi -> !fi.bookkeeping()).map(FieldInfo::name).toList();
        List<Integer> stepList = steps(layout);
        int nRows = count(rowAxis, fieldList, looks, stepList);
        int nCols = count(colAxis, fieldList, looks, stepList);
        checkCount("--tf", tfs, nRows);
        if (nRows == 0 || nCols == 0) {
            throw new RenderOptions.UsageException("nothing to draw: no " + (nRows == 0 ? rowAxis : colAxis).name().toLowerCase(Locale.ROOT)
                    + " to lay out (the fields a file holds besides VTK's masks, or those --fields names)");
        }
        checkCount("--tf2d", tf2ds, nRows);

        Cell[][] cells = new Cell[nRows][nCols];
        for (int r = 0; r < nRows; r++) {
            for (int c = 0; c < nCols; c++) {
                int input = pickIndex(Axis.INPUTS, rowAxis, r, colAxis, c, 0);
                String f = rowAxis == Axis.FIELDS ? fieldList.get(r) : colAxis == Axis.FIELDS ? fieldList.get(c)
                        : field != null ? field : datasets.get(input) != null ? datasets.get(input).defaultField() : null;
                Look look = looks.get(pickIndex(Axis.MODES, rowAxis, r, colAxis, c, 0));
                int step = rowAxis == Axis.TIMES ? stepList.get(r) : colAxis == Axis.TIMES ? stepList.get(c) : time;
                cells[r][c] = new Cell(input, f, look, step);
            }
        }
        List<String> rowLabels = labels(rowAxis, nRows, fieldList, looks, stepList);
        List<String> colLabels = labels(colAxis, nCols, fieldList, looks, stepList);

        int label = Math.max(18, size / 12);
        Font font = new Font(Font.SANS_SERIF, Font.PLAIN, (int) (label * 0.6));
        BufferedImage probe = new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB);
        Graphics2D pg = probe.createGraphics();
        FontMetrics pfm = pg.getFontMetrics(font);
        int rowLabel = 12;
        for (String s : rowLabels) {
            rowLabel = Math.max(rowLabel, pfm.stringWidth(s) + 16);
        }
        pg.dispose();
        // the grid (4 bytes a pixel) and one cell's frame beside it, before either is made
        long gridW = rowLabel + (long) nCols * size;
        long gridH = label + (long) nRows * size;
        String tooBig = volvis.volume.MemoryBudget.refusal(4 * gridW * gridH + volvis.io.Png.BYTES_PER_PIXEL * (long) size * size);
        if (tooBig != null) {
            throw new IOException("a " + gridW + " x " + gridH + " figure of " + nRows + " x " + nCols + " cells " + tooBig);
        }
        BufferedImage grid = new BufferedImage((int) gridW, (int) gridH, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = grid.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(new Color(0x18, 0x18, 0x1c));
        g.fillRect(0, 0, grid.getWidth(), grid.getHeight());
        g.setFont(font);
        FontMetrics fm = g.getFontMetrics();
        g.setColor(Color.WHITE);
        for (int c = 0; c < nCols; c++) {
            String text = fit(colLabels.get(c), fm, size - 4);
            g.drawString(text, rowLabel + c * size + (size - fm.stringWidth(text)) / 2, label - fm.getDescent() - 2);
        }
        for (int r = 0; r < nRows; r++) {
            g.drawString(rowLabels.get(r), 8, label + r * size + size / 2 + fm.getAscent() / 2);
        }
        // the cells that show one scene (an input's field at a step, with a row's transfer functions), in the grid's order:
        // each scene is made once, its cells drawn, and then let go, so that a figure holds one scene's volume and gradient
        // at a time however many cells it has
        Map<String, List<int[]>> groups = new java.util.LinkedHashMap<>();
        for (int r = 0; r < nRows; r++) {
            for (int c = 0; c < nCols; c++) {
                Cell cell = cells[r][c];
                groups.computeIfAbsent(cell.input + "\u0000" + cell.field + "\u0000" + cell.step + "\u0000" + r, k -> new ArrayList<>())
                        .add(new int[] {r, c});
            }
        }
        // the cells of an input share one camera (its grid's): the first scene's, kept as the camera, not the volume
        Map<String, Camera> cameras = new HashMap<>();
        int failed = 0;
        String firstFailure = null;
        try (RaycastRenderer renderer = new RaycastRenderer(RenderOptions.threadCount(threads))) {
            for (List<int[]> group : groups.values()) {
                int row = group.get(0)[0];
                Cell head = cells[row][group.get(0)[1]];
                // the gradient only where a cell is lit or classified by it, the 2D default only where a cell shows it
                boolean gradient = group.stream().anyMatch(rc -> cells[rc[0]][rc[1]].look.needsGradient());
                boolean twoD = group.stream().anyMatch(rc -> cells[rc[0]][rc[1]].look.mode == volvis.render.RenderMode.TF2D);
                boolean timesOnAxis = rowAxis == Axis.TIMES || colAxis == Axis.TIMES;
                Scene scene = null;
                String sceneFault = null;
                try {
                    scene = scene(head, row, stepList, timesOnAxis);
                } catch (IOException | RuntimeException e) {
                    sceneFault = Errors.oneLine(e);
                } catch (OutOfMemoryError e) {
                    sceneFault = files.get(head.input) + ": not enough memory for this cell's volume (raise -Xmx)";
                }
                // a gradient that does not fit fails the cells that need it, not the others of the scene
                String gradientFault = null;
                if (scene != null && gradient) {
                    try {
                        scene = withGradient(scene, head, row, stepList, timesOnAxis, twoD);
                    } catch (IOException | RuntimeException e) {
                        gradientFault = Errors.oneLine(e);
                    } catch (OutOfMemoryError e) {
                        gradientFault = files.get(head.input) + ": not enough memory for the gradient (raise -Xmx)";
                    }
                }
                for (int[] rc : group) {
                    Cell cell = cells[rc[0]][rc[1]];
                    int x = rowLabel + rc[1] * size;
                    int y = label + rc[0] * size;
                    String fault = sceneFault != null ? sceneFault
                            : cell.look.needsGradient() ? gradientFault : null;
                    if (fault == null) {
                        try {
                            drawCell(g, renderer, scene, cell, shape, map, legends, cameras, x, y);
                        } catch (RenderOptions.UsageException e) {
                            throw e;
                        } catch (IOException | RuntimeException e) {
                            fault = Errors.oneLine(e);
                        } catch (OutOfMemoryError e) {
                            fault = files.get(cell.input) + ": not enough memory for a " + size + " x " + size + " cell (raise -Xmx)";
                        }
                    }
                    if (fault != null) {
                        // a cell that cannot be rendered says why, and the grid goes on
                        failed++;
                        firstFailure = firstFailure != null ? firstFailure : fault;
                        faults.add(fault);
                        g.setColor(new Color(0xE0, 0x70, 0x60));
                        // within its own cell, however long the message
                        g.setClip(x, y, size, size);
                        drawWrapped(g, fault, x + 6, y + fm.getHeight(), size - 12);
                        g.setClip(null);
                        g.setColor(Color.WHITE);
                    }
                }
            }
        }
        g.dispose();
        if (failed == nRows * nCols) {
            // nothing to show: an error, as render gives it
            throw new IOException("no cell could be drawn: " + firstFailure);
        }
        Png.write(grid, out);
        // a partial figure says on stderr what its red cells say (each fault once), so that a script can tell
        for (String fault : faults) {
            spec.commandLine().getErr().println("volvis: " + fault + " (drawn in red in its cells)");
        }
        spec.commandLine().getOut().printf(Locale.ROOT, "wrote %s (%d x %d: %d rows of %s x %d columns of %s)%n", out, grid.getWidth(),
                grid.getHeight(), nRows, rowAxis.name().toLowerCase(Locale.ROOT), nCols, colAxis.name().toLowerCase(Locale.ROOT));
        return 0;
    }

    private static Axis axis(String option, String s) {
        try {
            return Axis.valueOf(s.trim().toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(option + " must be fields, modes, times or inputs, not '" + s + "'");
        }
    }

    private List<Integer> steps(Dataset d) {
        List<Integer> out = new ArrayList<>();
        if (times == null || times.trim().equals("all")) {
            for (int s = 0; s < d.steps(); s++) {
                out.add(s);
            }
            return out;
        }
        for (String t : times.split(",")) {
            try {
                out.add(Integer.parseInt(t.trim()));
            } catch (NumberFormatException e) {
                throw new RenderOptions.UsageException("--times takes step numbers or all, not '" + t.trim() + "'");
            }
        }
        return out;
    }

    private int count(Axis a, List<String> fieldList, List<Look> looks, List<Integer> stepList) {
        return switch (a) {
            case FIELDS -> fieldList.size();
            case MODES -> looks.size();
            case TIMES -> stepList.size();
            case INPUTS -> files.size();
        };
    }

    private static int pickIndex(Axis want, Axis rowAxis, int r, Axis colAxis, int c, int fixed) {
        return rowAxis == want ? r : colAxis == want ? c : fixed;
    }

    private List<String> labels(Axis a, int n, List<String> fieldList, List<Look> looks, List<Integer> stepList) {
        List<String> out = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            out.add(switch (a) {
                case FIELDS -> fieldList.get(i);
                case MODES -> looks.get(i).label();
                case TIMES -> {
                    int s = stepList.get(i);
                    double[] t = datasets.get(layoutInput).times();
                    yield "step " + s + (s >= 0 && s < t.length ? " (t = " + InfoCommand.num(t[s]) + ")" : "");
                }
                case INPUTS -> files.get(i).getFileName().toString();
            });
        }
        return out;
    }

    /** Per input and field, the histogram over the steps the grid shows (one read of them for all its cells). */
    private final Map<String, Histogram> overSteps = new HashMap<>();
    /** Per input, why it could not be opened, or null where it opened (beside {@link #datasets}, null there). */
    private final List<IOException> openFailures = new ArrayList<>();
    /** The input whose fields and steps lay the figure out: the first that opened. */
    private int layoutInput;
    /** The faults of the cells that could not be drawn, each once, in the order met. */
    private final java.util.Set<String> faults = new java.util.LinkedHashSet<>();
    /** The inputs whose empty image ({@link Volume#nothingToDraw}) was already said. */
    private final java.util.Set<Integer> warnedEmpty = new java.util.HashSet<>();

    /** Renders {@code cell} of {@code scene} into the grid at (x, y), with its input's camera. */
    private void drawCell(Graphics2D g, RaycastRenderer renderer, Scene scene, Cell cell, RenderSettings shape, volvis.render.ColourMap map,
            boolean legends, Map<String, Camera> cameras, int x, int y) throws IOException {
        RenderSettings s = shape.toBuilder().jitter(jitter).mode(cell.look.mode).shading(cell.look.shading)
                .colourMap(map).window(colourWindow).legend(legends).build();
        // render's camera: a slicer cell of an x, y or z plane faces it unless an angle is given
        boolean slicer = cell.look.mode == volvis.render.RenderMode.SLICER;
        Camera camera = cameras.computeIfAbsent(cell.input + (slicer ? " slicer" : ""), k -> RenderOptions.camera(scene.volume(), slicer,
                s.slice(), azimuth, elevation, 0, datasets.get(cell.input).anatomicalFrame()));
        // a --step too small for an input is a bad argument, as render and bench take it
        RenderOptions.checkStep(files.get(cell.input), scene.volume(), s);
        RenderResult img = renderer.render(scene, camera, size, size, s);
        g.drawImage(volvis.io.ColourLegend.image(img, volvis.io.ColourLegend.of(scene.volume(), scene.transferFunction(), s)), x, y, null);
    }

    /**
     * The scene of a cell without its gradient: its volume, the row's 1D transfer function or the field's default, and
     * the row's 2D function or none ({@link #withGradient} adds the gradient and the 2D default).
     */
    private Scene scene(Cell cell, int row, List<Integer> stepList, boolean timesOnAxis) throws IOException {
        Dataset d = datasets.get(cell.input);
        if (d == null) {
            throw openFailures.get(cell.input);
        }
        Volume v = d.read(cell.field, cell.step, LoadProgress.NONE);
        if (warnedEmpty.add(cell.input)) {
            RenderOptions.warnIfNothingToDraw(files.get(cell.input), v, spec.commandLine().getErr());
        }
        Path tfPath = pick(tfs, row);
        Path tf2Path = pick(tf2ds, row);
        TransferFunction t1 = tfPath != null ? RenderOptions.transferFunction(tfPath, v)
                : DefaultTransferFunctions.forVolume(v, histogram(d, cell, v, stepList, timesOnAxis), TransferFunction.unitDistance(v));
        TransferFunction2D t2 = tf2Path != null ? new TransferFunction2D(PresetIO.read2D(tf2Path)) : new TransferFunction2D(List.of());
        return new Scene(v, null, t1, t2);
    }

    /** {@code base} with its volume's gradient, and where {@code twoD} the field's 2D default unless the row gives one. */
    private Scene withGradient(Scene base, Cell cell, int row, List<Integer> stepList, boolean timesOnAxis, boolean twoD) throws IOException {
        Volume v = base.volume();
        GradientVolume gr;
        try {
            gr = GradientVolume.of(v);
        } catch (volvis.volume.NotEnoughMemoryException e) {
            throw new IOException(files.get(cell.input) + ": " + e.getMessage(), e);
        }
        TransferFunction2D t2 = base.transferFunction2D();
        if (twoD && pick(tf2ds, row) == null) {
            double[] sp = v.spacing();
            Histogram h = histogram(datasets.get(cell.input), cell, v, stepList, timesOnAxis);
            t2 = DefaultTransferFunctions.twoD(gr, JointHistogram.of(gr, 256, 128), h, Math.min(sp[0], Math.min(sp[1], sp[2])));
        }
        return new Scene(v, gr, base.transferFunction(), t2);
    }

    /** The histogram the field's defaults are placed over: over the steps the grid shows, so that a row of times shares them. */
    private Histogram histogram(Dataset d, Cell cell, Volume v, List<Integer> stepList, boolean timesOnAxis) throws IOException {
        if (!timesOnAxis || stepList.size() <= 1) {
            return v.histogram();
        }
        String key = cell.input + "\u0000" + cell.field;
        Histogram h = overSteps.get(key);
        if (h == null) {
            h = d.histogramOver(cell.field, stepList, f -> { });
            overSteps.put(key, h);
        }
        return h;
    }

    private void checkCount(String option, List<Path> list, int nRows) {
        if (list != null && list.size() != 1 && list.size() != nRows) {
            throw new RenderOptions.UsageException(option + " needs one file, or one per row (" + nRows + "), not " + list.size());
        }
    }

    private static Path pick(List<Path> list, int i) {
        if (list == null) {
            return null;
        }
        Path p = list.size() == 1 ? list.get(0) : list.get(i);
        return p.toString().equals("-") ? null : p;
    }

    private static String fit(String s, FontMetrics fm, int width) {
        if (fm.stringWidth(s) <= width) {
            return s;
        }
        String t = s;
        while (t.length() > 1 && fm.stringWidth(t + "…") > width) {
            t = t.substring(0, t.length() - 1);
        }
        return t + "…";
    }

    /** Draws {@code text} in lines of at most {@code width}, broken at spaces, and a word longer than a line (a path) across lines. */
    private static void drawWrapped(Graphics2D g, String text, int x, int y, int width) {
        FontMetrics fm = g.getFontMetrics();
        StringBuilder line = new StringBuilder();
        List<String> words = new ArrayList<>();
        for (String word : text.split(" ")) {
            // a word too long for a line is cut into pieces that fit, after a '/' where one is near
            while (word.length() > 1 && fm.stringWidth(word) > width) {
                int cut = 1;
                while (cut < word.length() && fm.stringWidth(word.substring(0, cut + 1)) <= width) {
                    cut++;
                }
                int slash = word.lastIndexOf('/', cut - 1);
                cut = slash >= cut / 2 ? slash + 1 : cut;
                words.add(word.substring(0, cut));
                word = word.substring(cut);
            }
            words.add(word);
        }
        for (String word : words) {
            if (line.length() > 0 && fm.stringWidth(line + " " + word) > width) {
                g.drawString(line.toString(), x, y);
                y += fm.getHeight();
                line.setLength(0);
            }
            line.append(line.length() > 0 ? " " : "").append(word);
        }
        g.drawString(line.toString(), x, y);
    }
}
