package volvis.app;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import volvis.io.Dataset;
import volvis.io.LoadProgress;
import volvis.io.PresetIO;
import volvis.io.VolumeIO;
import volvis.render.Camera;
import volvis.render.ColourMap;
import volvis.render.Interpolation;
import volvis.render.Phong;
import volvis.render.RenderMode;
import volvis.render.RenderSettings;
import volvis.render.Scene;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.volume.GradientVolume;
import volvis.volume.Volume;

/** The options `render` and `bench` share: what to load and how to trace it. */
final class RenderOptions {
    @Parameters(index = "0", paramLabel = "FILE", description = "A volume file, a .pvd collection, or a folder or glob of numbered files.")
    Path file;

    @Option(names = "--mode", defaultValue = "composite", completionCandidates = RenderMode.Labels.class,
            description = "One of ${COMPLETION-CANDIDATES} (default: ${DEFAULT-VALUE}).")
    String mode;

    @Option(names = "--tf", paramLabel = "PRESET", description = "1D transfer function: a ParaView preset file (.json; FILE.json#NAME for one of several), a bundled "
            + "preset (ct-stent, asteroid-prs, asteroid-tev, asteroid-v02, asteroid-v03) or a CT preset placed from the data "
            + "(ct-soft-tissue, ct-bone, ct-vessels).")
    Path tf;

    @Option(names = "--tf2d", paramLabel = "WIDGETS.json", description = "2D transfer function (volvis-tf2d layout).")
    Path tf2d;

    @Option(names = "--shading", description = "Phong shading (ambient 0.1, diffuse 0.7, specular 0.2, shininess 10).")
    boolean shading;

    @Option(names = "--size", defaultValue = "512", description = "Image width and height in pixels, 1 to 16384 (default: ${DEFAULT-VALUE}).")
    int size;

    @Option(names = "--step", defaultValue = "0", description = "Sample step in world units (default: half the smallest spacing, or the least step that renders the volume where its spacings differ by thousands of times).")
    double step;

    @Option(names = "--azimuth", description = "Camera azimuth in degrees (default: 0); about +y, or about superior for a body in RAS or LPS, seen first from the front. With neither angle given, the slicer faces its x, y or z plane and a 2D image is seen face on; an angle given, 0 too, turns from the reset view, which may see them edge on.")
    Double azimuth;

    @Option(names = "--elevation", description = "Camera elevation in degrees (default: 0); towards +y, or towards superior for a body in RAS or LPS. The slicer's plane is faced only with neither angle given (see --azimuth).")
    Double elevation;

    @Option(names = "--field", description = "Field to render (default: the first; info lists them).")
    String field;

    @Option(names = "--time", defaultValue = "0", description = "Time step, from 0 (default: ${DEFAULT-VALUE}).")
    int time;

    @Option(names = "--interpolation", defaultValue = "trilinear", description = "nearest, trilinear, cubic-bspline (prefiltered, interpolating) or catmull-rom (default: ${DEFAULT-VALUE}).")
    String interpolation;

    @Option(names = "--jitter", defaultValue = "0", description = "Jitter each ray's start by up to this fraction of a step, 0 to 1 (default: ${DEFAULT-VALUE}).")
    double jitter;

    @Option(names = "--slice", defaultValue = "view:0.5", paramLabel = "AXIS[:POS]",
            description = "The slicer's plane: view, or the grid's x, y or z axis (also named sagittal, coronal and axial, which they are in a body stored in that order), at POS from 0 to 1 through the volume (default: ${DEFAULT-VALUE}). A body in RAS or LPS shows its planes as radiologists read them: sagittal from the left, coronal from the front, axial from the feet.")
    String slice;

    @Option(names = "--colormap", paramLabel = "MAP", completionCandidates = ColourMap.Labels.class,
            description = "Colours of the modes that map one value per ray (slicer, mip, minip, average): ${COMPLETION-CANDIDATES}"
                    + " (tf: the transfer function's; default: grey).")
    String colourMap;

    @Option(names = "--window", paramLabel = "LO,HI",
            description = "The values at the colour map's two ends, below and above which it holds its end colours (a CT's soft"
                    + " tissue in Hounsfield units: -160,240). Default: the slicer's window spans the values of interest (the 2nd"
                    + " to the 99.5th percentile of the values outside the background), the other modes' the whole range.")
    String window;

    @Option(names = "--colour", description = "The same as --colormap tf.")
    boolean colour;

    @Option(names = "--legend", negatable = true,
            description = "Draw a colour legend (bar, min, max, field) with a colour-mapped mode (default: on for viridis, magma and cool-warm).")
    Boolean legend;

    @Mixin
    SurfaceOptions surfaces = new SurfaceOptions();

    @Option(names = "--threads", defaultValue = "0", description = "Render threads, 1 to 256; 0 (the default) uses all cores.")
    int threads;

    /** The most render threads asked for: more than any desktop's cores, fewer than a process may start. */
    static final int MAX_THREADS = 256;

    /** Checks the options that picocli cannot, and turns them into settings. */
    RenderSettings settings() {
        RenderMode m;
        try {
            m = RenderMode.fromLabel(mode);
        } catch (IllegalArgumentException e) {
            throw new UsageException(e.getMessage());
        }
        Interpolation interp = interpolation(interpolation);
        if (size < 1 || size > 16384) {
            throw new UsageException("--size must lie in 1..16384: " + size);
        }
        checkSampling(step, jitter, threads);
        checkAngles(azimuth, elevation);
        ColourMap map = colourMap(colourMap, colour);
        return surfaces.apply(RenderSettings.builder()).slice(parseSlice(slice)).mode(m).interpolation(interp).step(step).shading(shading)
                .phong(Phong.DEFAULT).jitter(jitter).colourMap(map).window(parseWindow(window))
                .legend(legend != null ? legend : map.legendByDefault()).build();
    }

    /** {@code --window LO,HI} as a window; automatic without it. */
    static volvis.render.ColourWindow parseWindow(String s) {
        if (s == null) {
            return volvis.render.ColourWindow.AUTO;
        }
        String[] parts = s.split(",", -1);
        try {
            if (parts.length == 2) {
                return new volvis.render.ColourWindow(Double.parseDouble(parts[0].trim()), Double.parseDouble(parts[1].trim()));
            }
        } catch (IllegalArgumentException e) {
            // a number that is none (NumberFormatException is one) or a window refused: said below
        }
        throw new UsageException("--window must be two numbers LO,HI within a float's range, LO below HI: " + s);
    }

    /** The map {@code --colormap} names, or the transfer function's for {@code --colour}; grey without either. */
    static ColourMap colourMap(String name, boolean colour) {
        if (name == null) {
            return colour ? ColourMap.TRANSFER_FUNCTION : ColourMap.GREY;
        }
        ColourMap m;
        try {
            m = ColourMap.fromLabel(name);
        } catch (IllegalArgumentException e) {
            throw new UsageException(e.getMessage());
        }
        if (colour && m != ColourMap.TRANSFER_FUNCTION) {
            throw new UsageException("--colour means --colormap tf, not " + m.label());
        }
        return m;
    }

    static volvis.render.Slice parseSlice(String s) {
        String[] parts = s.trim().toLowerCase(java.util.Locale.ROOT).split(":", 2);
        volvis.render.Slice.Axis axis = switch (parts[0]) {
            case "view" -> volvis.render.Slice.Axis.VIEW;
            case "x", "sagittal" -> volvis.render.Slice.Axis.X;
            case "y", "coronal" -> volvis.render.Slice.Axis.Y;
            case "z", "axial" -> volvis.render.Slice.Axis.Z;
            default -> throw new UsageException("--slice axis must be view, x, y or z, not '" + parts[0] + "'");
        };
        double pos = 0.5;
        if (parts.length > 1) {
            try {
                pos = Double.parseDouble(parts[1]);
            } catch (NumberFormatException e) {
                throw new UsageException("--slice position must be a number from 0 to 1, not '" + parts[1] + "'");
            }
        }
        if (!(pos >= 0 && pos <= 1)) {
            throw new UsageException("--slice position must lie in [0, 1]: " + pos);
        }
        return new volvis.render.Slice(axis, pos);
    }

    int threadCount() {
        return threadCount(threads);
    }

    /** The render threads {@code --threads N} asks for: N, or all cores for 0. */
    static int threadCount(int threads) {
        return threads > 0 ? threads : Runtime.getRuntime().availableProcessors();
    }

    /** A usage error unless --step, --jitter and --threads hold values a render can use (render and figure alike). */
    static void checkSampling(double step, double jitter, int threads) {
        if (!(step >= 0 && step < Double.POSITIVE_INFINITY)) {
            throw new UsageException("--step must be a finite number of world units, 0 for half the smallest spacing: " + step);
        }
        if (!(jitter >= 0 && jitter <= 1)) {
            throw new UsageException("--jitter must lie in [0, 1]: " + jitter);
        }
        if (threads < 0 || threads > MAX_THREADS) {
            throw new UsageException("--threads must lie in 0.." + MAX_THREADS + " (0: all cores): " + threads);
        }
    }

    /** Loads the volume and the transfer functions, and the gradient if {@code settings} need it. */
    Scene scene(RenderSettings settings) throws IOException {
        Dataset d = VolumeIO.open(file);
        frame = d.anatomicalFrame();
        return loadScene(d, file, field, time, tf, tf2d, settings);
    }

    /** The anatomical frame of the file {@link #scene} loaded ("RAS", "LPS" or null), which places the reset view. */
    private String frame;

    /** A usage error unless the camera's angles are finite: picocli takes NaN and Infinity for a double. */
    /** A usage error unless {@code --azimuth} and {@code --elevation}, where given (not null), are finite. */
    static void checkAngles(Double azimuth, Double elevation) {
        if (azimuth != null && !Double.isFinite(azimuth)) {
            throw new UsageException("--azimuth must be a finite number of degrees: " + azimuth);
        }
        if (elevation != null && !Double.isFinite(elevation)) {
            throw new UsageException("--elevation must be a finite number of degrees: " + elevation);
        }
    }

    /** The filter {@code name} names on the command line, or a usage error that lists them. */
    static Interpolation interpolation(String name) throws UsageException {
        Interpolation interp = Interpolation.byCliName(name);
        if (interp == null) {
            throw new UsageException("unknown interpolation '" + name + "' (" + Interpolation.cliNames() + ")");
        }
        return interp;
    }

    /**
     * The scene for {@code file}: its volume, the given or default transfer functions, and the gradient if needed. The
     * 2D function's default (a pass over the joint histogram) is made only for a mode that colours by it.
     */
    static Scene loadScene(Path file, String field, int time, Path tf, Path tf2d, RenderSettings settings) throws IOException {
        return loadScene(VolumeIO.open(file), file, field, time, tf, tf2d, settings);
    }

    /** {@link #loadScene(Path, String, int, Path, Path, RenderSettings)} of {@code d}, opened from {@code file}. */
    private static Scene loadScene(Dataset d, Path file, String field, int time, Path tf, Path tf2d, RenderSettings settings)
            throws IOException {
        // a field or a step the file does not have is a bad argument (exit 2), found once the file is open
        String lacking = d.lacks(field, time);
        if (lacking != null) {
            throw new UsageException(file + ": " + lacking);
        }
        Volume v = d.read(field != null ? field : d.defaultField(), time, LoadProgress.NONE);
        TransferFunction t = tf != null ? transferFunction(tf, v) : TransferFunction.defaultFor(v);
        GradientVolume g;
        try {
            g = settings.needsGradient() ? GradientVolume.of(v) : null;
        } catch (volvis.volume.NotEnoughMemoryException e) {
            throw new IOException(file + ": " + e.getMessage(), e);
        }
        TransferFunction2D t2;
        if (tf2d != null) {
            t2 = new TransferFunction2D(PresetIO.read2D(tf2d));
        } else if (g != null && settings.mode().definition().colouring() == volvis.render.ModeDefinition.Colouring.TRANSFER_FUNCTION_2D) {
            t2 = TransferFunction2D.defaultFor(g);
        } else {
            t2 = new TransferFunction2D(java.util.List.of());
        }
        return new Scene(v, g, t, t2);
    }

    /**
     * The 1D transfer function {@code tf} names for {@code v}: a file, a bundled preset (asteroid-tev,
     * ct-stent), or a CT preset placed from the data (ct-soft-tissue, ct-bone, ct-vessels).
     */
    static TransferFunction transferFunction(Path tf, Volume v) throws IOException {
        String name = tf.toString();
        if (!java.nio.file.Files.exists(tf) && volvis.tf.CtPresets.NAMES.contains(name)) {
            return volvis.tf.CtPresets.create(name, v, volvis.tf.CtPresets.TOP_OPACITY);
        }
        checkPresetWord(tf);
        return PresetIO.read1D(tf);
    }

    /**
     * Refuses, as a bad argument, a bare {@code --tf} word (no folder, extension or {@code #}) that is neither a file nor a
     * preset's name, saying which presets there are.
     */
    static void checkPresetWord(Path tf) {
        String name = tf.toString();
        if (!java.nio.file.Files.exists(tf) && !name.contains("/") && !name.contains(java.io.File.separator) && !name.contains(".")
                && !name.contains("#") && !PresetIO.bundledNames().contains(name) && !volvis.tf.CtPresets.NAMES.contains(name)) {
            List<String> all = new java.util.ArrayList<>(PresetIO.bundledNames());
            all.addAll(volvis.tf.CtPresets.NAMES);
            throw new UsageException("--tf: no preset or file '" + name + "' (presets: " + String.join(", ", all) + ")");
        }
    }

    /** {@link #camera(Volume, boolean, volvis.render.Slice, Double, Double, double)} with this command's options. */
    Camera camera(Volume v, double extraAzimuth) {
        return camera(v, isSlicer(mode), parseSlice(slice), azimuth, elevation, extraAzimuth, frame);
    }

    /**
     * The camera of render, bench and figure: as {@code azimuth} and {@code elevation} give it (each 0 where null), turned
     * by {@code extraAzimuth} degrees about +y; but in the slicer with neither given, its x, y or z plane is faced (from
     * the + side of that grid axis, or for a body in RAS or LPS the side {@link Camera#planeSide} gives, with the window's
     * up: {@link Camera#facing}), so that the slice is seen rather than edge on.
     */
    static Camera camera(Volume v, boolean slicer, volvis.render.Slice slice, Double azimuth, Double elevation, double extraAzimuth,
            String frame) {
        // the window's reset view: a body in RAS or LPS from the front, superior up; else DESIGN.md's camera
        // a sheet (a 2D image) face on (Camera.home)
        double[] home = Camera.home(frame, v);
        double[] normal = azimuth == null && elevation == null && slicer ? slice.axis().worldDirection(v) : null;
        if (normal != null) {
            return Camera.facing(v, turned(Camera.planeSide(normal, frame), extraAzimuth, home), 1.0, home);
        }
        return Camera.resetFor(v, (azimuth != null ? azimuth : 0) + extraAzimuth, elevation != null ? elevation : 0, 1.0, home);
    }

    /**
     * {@code d} turned by {@code degrees} about the up of {@code home} (rows right, up, back), as an azimuth turns the eye
     * (back towards right); about +y for DESIGN.md's camera, to the last bit.
     */
    static double[] turned(double[] d, double degrees, double[] home) {
        double t = Math.toRadians(degrees);
        double r = d[0] * home[0] + d[1] * home[1] + d[2] * home[2];
        double u = d[0] * home[3] + d[1] * home[4] + d[2] * home[5];
        double b = d[0] * home[6] + d[1] * home[7] + d[2] * home[8];
        return Camera.inHome(home, r * Math.cos(t) + b * Math.sin(t), u, -r * Math.sin(t) + b * Math.cos(t));
    }

    private static boolean isSlicer(String mode) {
        try {
            return RenderMode.fromLabel(mode) == RenderMode.SLICER;
        } catch (IllegalArgumentException e) {
            return false;
        }
    }

    /**
     * Before the file's frames: refuses a {@code --step} too small for its volume (a bad argument, exit 2) and says on
     * {@code err} if its image will be empty, each naming the file.
     */
    void vet(Scene scene, RenderSettings s, java.io.PrintWriter err) {
        checkStep(file, scene.volume(), s);
        warnIfNothingToDraw(file, scene.volume(), err);
        if (shading && !s.mode().shades() && !s.mode().alwaysLit()) {
            err.println("volvis: --shading does nothing in " + s.mode().label() + ": it lights " + litModes());
        }
        if (window != null && (!s.mode().usesColourMap() || s.colourMap() == volvis.render.ColourMap.TRANSFER_FUNCTION)) {
            err.println("volvis: --window does nothing in " + s.mode().label() + (s.mode().usesColourMap() ? " with --colormap tf" : "")
                    + ", which colours through its transfer function: a window is for the colour maps of "
                    + modesList(volvis.render.RenderMode::usesColourMap));
        }
        if (Boolean.TRUE.equals(legend) && !s.mode().usesColourMap()) {
            err.println("volvis: --legend does nothing in " + s.mode().label() + ", which colours through its transfer function: a legend is"
                    + " drawn for " + modesList(volvis.render.RenderMode::usesColourMap));
        }
    }

    /** Refuses, before rendering, a --size whose image the heap cannot hold ({@link volvis.io.Png#refusal}). */
    void checkImageFits() throws IOException {
        String tooBig = volvis.io.Png.refusal(size, size);
        if (tooBig != null) {
            throw new IOException("--size " + size + ": " + tooBig);
        }
    }

    /**
     * Says on {@code err} when the slicer's plane of the grid is seen nearly edge on (within about 6 degrees) from the
     * angles given: a thin line or nothing, where leaving the angles out faces it.
     */
    void warnIfEdgeOn(Volume v, RenderSettings s, Camera c, java.io.PrintWriter err) {
        double[] n = s.mode() == volvis.render.RenderMode.SLICER && (azimuth != null || elevation != null)
                ? s.slice().axis().worldDirection(v) : null;
        if (n == null) {
            return;
        }
        double[] e = c.eye();
        double[] m = v.centre();
        double[] d = {m[0] - e[0], m[1] - e[1], m[2] - e[2]};
        double cos = Math.abs(d[0] * n[0] + d[1] * n[1] + d[2] * n[2])
                / Math.sqrt((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]));
        if (cos < 0.1) {
            err.println("volvis: the slicer's " + s.slice().axis().name().toLowerCase(java.util.Locale.ROOT) + " plane is seen edge on from the angle given;"
                    + " leave out --azimuth and --elevation to face it");
        }
    }

    /** The modes that --shading lights, for messages: "composite and tf2d". */
    static String litModes() {
        return modesList(volvis.render.RenderMode::shades);
    }

    /** The labels of the modes that pass {@code which}, for messages: "a, b and c". */
    private static String modesList(java.util.function.Predicate<volvis.render.RenderMode> which) {
        List<String> m = java.util.Arrays.stream(volvis.render.RenderMode.values()).filter(which).map(volvis.render.RenderMode::label).toList();
        return m.size() == 1 ? m.get(0) : String.join(", ", m.subList(0, m.size() - 1)) + " and " + m.get(m.size() - 1);
    }

    /**
     * Refuses, as a bad argument, an {@code --out} that is one of the {@code inputs} (the same file by another name too),
     * which writing the image would destroy.
     */
    static void checkOutIsNoInput(Path out, java.util.List<Path> inputs) {
        if (!java.nio.file.Files.exists(out)) {
            return;
        }
        for (Path in : inputs) {
            try {
                if (java.nio.file.Files.exists(in) && java.nio.file.Files.isSameFile(out, in)) {
                    throw new UsageException("--out " + out + " is the input " + in + ": the image would overwrite it");
                }
            } catch (java.io.IOException e) {
                // unreadable for the comparison: the reader or the writer says what is wrong with it
            }
        }
        // nor any other file that is not an image already: an input's separate data file (a .raw beside its header, a
        // series' member), a preset, anything else the user keeps; an older PNG is replaced, as a new image should
        if (java.nio.file.Files.isRegularFile(out) && !isPng(out)) {
            throw new UsageException("--out " + out + " exists and is not a PNG image: refusing to overwrite it");
        }
    }

    /** True if {@code f} starts with PNG's signature (or cannot be read, which the writer then says). */
    private static boolean isPng(Path f) {
        byte[] sig = {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
        try (java.io.InputStream in = java.nio.file.Files.newInputStream(f)) {
            byte[] head = in.readNBytes(sig.length);
            return java.util.Arrays.equals(head, sig) || head.length == 0;
        } catch (java.io.IOException e) {
            return true;
        }
    }

    /**
     * A frame of this file refused for memory (the cubic filter's copy, {@link volvis.volume.NotEnoughMemoryException}) or
     * out of it: one line naming the file, as a load's refusal does.
     */
    IOException memoryFault(Throwable e) {
        return new IOException(file + ": " + (e instanceof OutOfMemoryError ? "out of memory (raise -Xmx): " : "") + e.getMessage(), e);
    }

    /** Refuses a {@code --step} too small for {@code v}, naming {@code file}: a bad argument (exit 2). */
    static void checkStep(Object file, Volume v, RenderSettings s) {
        try {
            volvis.render.RaycastRenderer.checkStep(v, s);
        } catch (IllegalArgumentException e) {
            throw new UsageException(file + ": " + e.getMessage());
        }
    }

    /** Says on {@code err}, naming {@code file}, that {@code v}'s image will be empty, if it will ({@link Volume#nothingToDraw}). */
    static void warnIfNothingToDraw(Object file, Volume v, java.io.PrintWriter err) {
        String why = v.nothingToDraw();
        if (why != null) {
            err.println("volvis: " + file + ": " + why);
        }
    }

    /** A bad argument found after parsing: exit status 2. */
    static final class UsageException extends RuntimeException {
        UsageException(String message) {
            super(message);
        }
    }
}
