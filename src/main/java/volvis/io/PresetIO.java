package volvis.io;

import com.google.gson.Gson;
import com.google.gson.GsonBuilder;
import com.google.gson.JsonArray;
import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import com.google.gson.JsonParseException;
import com.google.gson.JsonParser;
import java.io.IOException;
import java.io.Reader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import volvis.tf.ColourSpace;
import volvis.tf.ControlPoint;
import volvis.tf.TFColor;
import volvis.tf.TransferFunction;
import volvis.tf.TriangleWidget;

/**
 * Transfer-function files.
 *
 * <p>1D: ParaView's JSON preset layout, a list of objects with {@code Name}, {@code RGBPoints} (flat
 * value, r, g, b quadruples) and {@code Points} (flat value, opacity, midpoint, sharpness quadruples).
 * The first preset of the list is read, or the one named ({@link #read1D(Path, String)}, {@code FILE.json#NAME});
 * its {@code Name} (else the file's name) names the function.
 * Our model keeps colour and opacity on the same points, so the points are the union of both lists'
 * values, the opacities evaluated piecewise linearly there and the colours blended in the preset's {@code ColorSpace}
 * ({@link ColourSpace}; RGB when it names none), which the function keeps and blends in. Midpoint and sharpness other than 0.5 and 0 are read as linear.
 *
 * <p>2D: our own layout, {@code {"format": "volvis-tf2d", "version": 1, "widgets": [{"baseIntensity": f,
 * "radius": r, "opacity": a, "color": [r, g, b]}, ...]}}.
 */
public final class PresetIO {
    static final String TF2D_FORMAT = "volvis-tf2d";

    private PresetIO() {
    }

    /** Where the presets that come with VolVis live on the class path, with an index of their names. */
    private static final String BUNDLED = "/volvis/presets/";

    /** The names of the presets that come with VolVis (ct-stent, asteroid-tev, ...), in absolute values. */
    public static List<String> bundledNames() {
        try (java.io.InputStream in = PresetIO.class.getResourceAsStream(BUNDLED + "index.txt")) {
            if (in == null) {
                return List.of();
            }
            return new String(in.readAllBytes(), StandardCharsets.UTF_8).lines().map(String::trim).filter(x -> !x.isEmpty()).toList();
        } catch (IOException e) {
            return List.of();
        }
    }

    /**
     * The 1D preset {@code nameOrPath}: a file if one exists there, otherwise the bundled preset of that
     * name ({@code --tf asteroid-tev} as well as {@code --tf my.json}).
     */
    public static TransferFunction read1D(String nameOrPath) throws IOException {
        Path file = Path.of(nameOrPath);
        if (Files.exists(file) || !bundledNames().contains(nameOrPath)) {
            return read1D(file);
        }
        try (java.io.InputStream in = PresetIO.class.getResourceAsStream(BUNDLED + nameOrPath + ".json")) {
            if (in == null) {
                throw new FileFormatException(file, "the bundled preset is missing from this build");
            }
            return read1D(file, JsonParser.parseString(new String(in.readAllBytes(), StandardCharsets.UTF_8)));
        }
    }

    /**
     * The first preset of {@code file}, or, for {@code FILE.json#NAME} where no file has the whole name, the preset
     * called NAME in FILE.json; a bundled preset's name also reads that preset.
     */
    public static TransferFunction read1D(Path file) throws IOException {
        if (!Files.exists(file)) {
            String s = file.toString();
            if (bundledNames().contains(s)) {
                return read1D(s);
            }
            for (int hash = s.indexOf('#'); hash > 0; hash = s.indexOf('#', hash + 1)) {
                Path named = Path.of(s.substring(0, hash));
                if (Files.isRegularFile(named)) {
                    return read1D(named, s.substring(hash + 1));
                }
            }
        }
        return read1D(file, parse(file));
    }

    /** The preset called {@code name} (one of {@link #names}) in {@code file}. */
    public static TransferFunction read1D(Path file, String name) throws IOException {
        List<JsonObject> all = presets(file, parse(file));
        List<String> names = names(file, all);
        int i = names.indexOf(name);
        if (i < 0) {
            throw new FileFormatException(file, "no preset named '" + name + "' (it holds " + listing(names) + ")");
        }
        return read1D(file, all.get(i), names.get(i));
    }

    /**
     * The names of the presets in {@code file}, in its order: each one's {@code Name}; one without a name is called
     * by the file's name when it is the only one, else "preset N" (N from 1).
     */
    public static List<String> names(Path file) throws IOException {
        return names(file, presets(file, parse(file)));
    }

    private static List<String> names(Path file, List<JsonObject> all) {
        List<String> names = new ArrayList<>();
        for (int i = 0; i < all.size(); i++) {
            String n = string(all.get(i), "Name");
            if (n == null || n.isBlank()) {
                n = all.size() == 1 ? String.valueOf(file.getFileName()).replaceFirst("(?i)\\.json$", "") : "preset " + (i + 1);
            }
            // a name the file gives twice is told apart by its count, so that each preset can be chosen
            String unique = n;
            for (int k = 2; names.contains(unique); k++) {
                unique = n + " (" + k + ")";
            }
            names.add(unique);
        }
        return names;
    }

    private static String listing(List<String> names) {
        int shown = Math.min(names.size(), 8);
        String s = String.join(", ", names.subList(0, shown));
        return names.size() > shown ? s + " and " + (names.size() - shown) + " more" : s;
    }

    /**
     * The presets of a file: the list's objects, or the one object it is. Of several, those without {@code RGBPoints}
     * (ParaView's categorical presets, which hold {@code IndexedColors}) are left out; one alone is kept, so that
     * reading it says what it lacks.
     */
    private static List<JsonObject> presets(Path file, JsonElement root) throws FileFormatException {
        List<JsonObject> all = new ArrayList<>();
        if (root.isJsonArray()) {
            for (JsonElement e : root.getAsJsonArray()) {
                if (e.isJsonObject()) {
                    all.add(e.getAsJsonObject());
                }
            }
        } else if (root.isJsonObject()) {
            all.add(root.getAsJsonObject());
        }
        if (all.isEmpty()) {
            throw new FileFormatException(file, "not a transfer-function preset (expected a list of objects with RGBPoints and Points)");
        }
        if (all.size() > 1) {
            List<JsonObject> continuous = all.stream().filter(o -> o.has("RGBPoints")).toList();
            if (continuous.isEmpty()) {
                throw new FileFormatException(file, "none of its " + all.size() + " presets has RGBPoints (categorical presets are not read)");
            }
            return continuous;
        }
        return all;
    }

    private static TransferFunction read1D(Path file, JsonElement root) throws IOException {
        List<JsonObject> all = presets(file, root);
        return read1D(file, all.get(0), names(file, all).get(0));
    }

    private static TransferFunction read1D(Path file, JsonObject preset, String name) throws IOException {
        double[] rgb = numbers(file, preset, "RGBPoints", 4);
        // without opacities, ParaView keeps the opacity function it has, by default a ramp from 0 to 1 over the range
        double[] pts = preset.has("Points") ? numbers(file, preset, "Points", 4) : new double[] {rgb[0], 0, 0.5, 0, rgb[rgb.length - 4], 1, 0.5, 0};
        // said in the list's own terms (which list, which value), before the points are built from them
        for (int i = 0; i < rgb.length; i += 4) {
            for (int c = 1; c < 4; c++) {
                if (!(rgb[i + c] >= 0 && rgb[i + c] <= 1)) {
                    throw new FileFormatException(file, "RGBPoints: the colour at value " + rgb[i] + " has a component " + rgb[i + c]
                            + " outside [0, 1]");
                }
            }
        }
        for (int i = 0; i < pts.length; i += 4) {
            if (!(pts[i + 1] >= 0 && pts[i + 1] <= 1)) {
                throw new FileFormatException(file, "Points: the opacity at value " + pts[i] + " is " + pts[i + 1] + ", outside [0, 1]");
            }
        }
        // every value of either list, as often as the list that repeats it most: two points at one value are a step
        // (the editor makes them when it clamps a point onto its neighbour), which one point would lose
        java.util.TreeMap<Double, Integer> values = new java.util.TreeMap<>();
        for (double[] list : new double[][] {rgb, pts}) {
            java.util.Map<Double, Integer> here = new java.util.HashMap<>();
            for (int i = 0; i < list.length; i += 4) {
                here.merge(list[i], 1, Integer::sum);
            }
            here.forEach((v, k) -> values.merge(v, k, Math::max));
        }
        String spaceName = string(preset, "ColorSpace");
        ColourSpace space = spaceName == null ? null : ColourSpace.ofParaViewName(spaceName);
        if (space == null) {
            // none given, or a name ParaView does not write: blended in RGB, as before colour spaces were read
            space = ColourSpace.RGB;
        }
        List<ControlPoint> points = new ArrayList<>();
        try {
            if (space == ColourSpace.DIVERGING) {
                whiteMiddles(rgb, pts, values);
            }
            for (var e : values.entrySet()) {
                double v = e.getKey();
                for (int j = 0; j < e.getValue(); j++) {
                    points.add(new ControlPoint(v, colourAt(rgb, v, j, space, at(pts, v, 1, j))));
                }
            }
        } catch (IllegalArgumentException e) {
            throw new FileFormatException(file, e.getMessage());
        }
        return new TransferFunction(points, name, space);
    }

    /**
     * Adds to {@code values} the middle of each Diverging colour segment that passes through white and that an opacity
     * point splits. The function blends between its own points, which are both lists' values, and a Diverging blend is
     * not the same curve once split; with white kept as a point, each half is again what the preset blends, but for the
     * half that an opacity point splits (README, "Transfer functions", says by how much).
     */
    private static void whiteMiddles(double[] rgb, double[] pts, java.util.Map<Double, Integer> values) {
        for (int i = 4; i < rgb.length; i += 4) {
            double x0 = rgb[i - 4];
            double x1 = rgb[i];
            boolean split = false;
            for (int k = 0; k < pts.length; k += 4) {
                split |= pts[k] > x0 && pts[k] < x1;
            }
            TFColor a = new TFColor(rgb[i - 3], rgb[i - 2], rgb[i - 1], 0);
            TFColor b = new TFColor(rgb[i + 1], rgb[i + 2], rgb[i + 3], 0);
            if (split && ColourSpace.divergesThroughWhite(a, b)) {
                values.merge((x0 + x1) / 2, 1, Math::max);
            }
        }
    }

    /**
     * The colour of the {@code j}-th point at {@code v}, with opacity {@code alpha}: the colour list's own where it has a
     * point there ({@link #at}), else its neighbours' blended in {@code space}, as the function blends them between its
     * points.
     */
    private static TFColor colourAt(double[] rgb, double v, int j, ColourSpace space, double alpha) {
        int n = rgb.length / 4;
        boolean own = v <= rgb[0] || v >= rgb[4 * (n - 1)];
        for (int i = 0; i < n && !own; i++) {
            own = rgb[4 * i] == v;
        }
        if (own) {
            return new TFColor(at(rgb, v, 1, j), at(rgb, v, 2, j), at(rgb, v, 3, j), alpha);
        }
        int i = 1;
        while (rgb[4 * i] < v) {
            i++;
        }
        TFColor a = new TFColor(rgb[4 * i - 3], rgb[4 * i - 2], rgb[4 * i - 1], 0);
        TFColor b = new TFColor(rgb[4 * i + 1], rgb[4 * i + 2], rgb[4 * i + 3], 0);
        return space.blend(a, b, (v - rgb[4 * i - 4]) / (rgb[4 * i] - rgb[4 * i - 4])).withAlpha(alpha);
    }

    /**
     * Component {@code c} of the {@code j}-th point at value {@code v} of a flat quadruple list: that point's own where
     * the list has one (its last, if it has fewer than j + 1 there), else the list's piecewise-linear interpolation.
     */
    private static double at(double[] quads, double v, int c, int j) {
        int seen = 0;
        int last = -1;
        for (int i = 0; i < quads.length; i += 4) {
            if (quads[i] == v) {
                if (seen == j) {
                    return quads[i + c];
                }
                seen++;
                last = i;
            }
        }
        return last >= 0 ? quads[last + c] : piecewise(quads, v, c);
    }

    /** Piecewise-linear interpolation of component {@code c} of a flat quadruple list at {@code v}. */
    private static double piecewise(double[] quads, double v, int c) {
        int n = quads.length / 4;
        if (v <= quads[0]) {
            return quads[c];
        }
        for (int i = 1; i < n; i++) {
            double x1 = quads[4 * i];
            if (v <= x1) {
                double x0 = quads[4 * (i - 1)];
                double y0 = quads[4 * (i - 1) + c];
                double y1 = quads[4 * i + c];
                return x1 > x0 ? y0 + (v - x0) / (x1 - x0) * (y1 - y0) : y1;
            }
        }
        return quads[4 * (n - 1) + c];
    }

    private static double[] numbers(Path file, JsonObject o, String key, int group) throws FileFormatException {
        JsonElement e = o.get(key);
        if (e == null || !e.isJsonArray()) {
            throw new FileFormatException(file, "preset has no " + key + " list");
        }
        JsonArray arr = e.getAsJsonArray();
        if (arr.size() == 0 || arr.size() % group != 0) {
            throw new FileFormatException(file, key + " must hold a non-empty multiple of " + group + " numbers, has " + arr.size());
        }
        double[] out = new double[arr.size()];
        for (int i = 0; i < out.length; i++) {
            JsonElement x = arr.get(i);
            if (!x.isJsonPrimitive() || !x.getAsJsonPrimitive().isNumber()) {
                throw new FileFormatException(file, key + " entry " + i + " is not a number: " + x);
            }
            out[i] = x.getAsDouble();
            if (!Double.isFinite(out[i])) {
                throw new FileFormatException(file, key + " entry " + i + " is not finite");
            }
        }
        for (int i = group; i < out.length; i += group) {
            if (out[i] < out[i - group]) {
                throw new FileFormatException(file, key + " values must not decrease (" + out[i - group] + " then " + out[i] + ")");
            }
        }
        return out;
    }

    public static void write1D(TransferFunction tf, String name, Path file) throws IOException {
        JsonArray rgb = new JsonArray();
        JsonArray pts = new JsonArray();
        for (ControlPoint p : tf.points()) {
            rgb.add(p.value());
            rgb.add(p.color().r());
            rgb.add(p.color().g());
            rgb.add(p.color().b());
            pts.add(p.value());
            pts.add(p.color().a());
            pts.add(0.5);
            pts.add(0.0);
        }
        JsonObject preset = new JsonObject();
        preset.addProperty("Name", name);
        preset.addProperty("ColorSpace", tf.colourSpace().paraViewName());
        preset.add("RGBPoints", rgb);
        preset.add("Points", pts);
        JsonArray root = new JsonArray();
        root.add(preset);
        Files.writeString(file, gson().toJson(root) + "\n", StandardCharsets.UTF_8);
    }

    public static List<TriangleWidget> read2D(Path file) throws IOException {
        JsonElement root = parse(file);
        if (!root.isJsonObject() || !root.getAsJsonObject().has("widgets")
                || !TF2D_FORMAT.equals(string(root.getAsJsonObject(), "format"))) {
            throw new FileFormatException(file, "not a 2D transfer function (expected {\"format\": \"" + TF2D_FORMAT + "\", \"widgets\": [...]})");
        }
        JsonElement version = root.getAsJsonObject().get("version");
        if (version != null && !(version.isJsonPrimitive() && version.getAsJsonPrimitive().isNumber() && version.getAsDouble() == 1)) {
            // a later layout may mean its fields otherwise: refused rather than half read
            throw new FileFormatException(file, "version " + version + " of the 2D layout is not supported (this VolVis reads version 1)");
        }
        JsonElement ws = root.getAsJsonObject().get("widgets");
        if (!ws.isJsonArray()) {
            throw new FileFormatException(file, "widgets must be a list");
        }
        List<TriangleWidget> out = new ArrayList<>();
        int i = 0;
        for (JsonElement e : ws.getAsJsonArray()) {
            if (!e.isJsonObject()) {
                throw new FileFormatException(file, "widget " + i + " is not an object");
            }
            JsonObject w = e.getAsJsonObject();
            try {
                double base = number(w, "baseIntensity");
                double radius = number(w, "radius");
                double opacity = number(w, "opacity");
                double[] c = colour(w);
                out.add(new TriangleWidget(base, radius, opacity, c[0], c[1], c[2]));
            } catch (IllegalArgumentException ex) {
                throw new FileFormatException(file, "widget " + i + ": " + ex.getMessage());
            }
            i++;
        }
        return out;
    }

    public static void write2D(List<TriangleWidget> widgets, Path file) throws IOException {
        JsonObject root = new JsonObject();
        root.addProperty("format", TF2D_FORMAT);
        root.addProperty("version", 1);
        JsonArray arr = new JsonArray();
        for (TriangleWidget w : widgets) {
            JsonObject o = new JsonObject();
            o.addProperty("baseIntensity", w.baseIntensity());
            o.addProperty("radius", w.radius());
            o.addProperty("opacity", w.opacity());
            JsonArray c = new JsonArray();
            c.add(w.r());
            c.add(w.g());
            c.add(w.b());
            o.add("color", c);
            arr.add(o);
        }
        root.add("widgets", arr);
        Files.writeString(file, gson().toJson(root) + "\n", StandardCharsets.UTF_8);
    }

    private static double number(JsonObject o, String key) {
        JsonElement e = o.get(key);
        if (e == null || !e.isJsonPrimitive() || !e.getAsJsonPrimitive().isNumber()) {
            throw new IllegalArgumentException("'" + key + "' must be a number");
        }
        return e.getAsDouble();
    }

    private static double[] colour(JsonObject o) {
        JsonElement e = o.get("color");
        if (e == null || !e.isJsonArray() || e.getAsJsonArray().size() != 3) {
            throw new IllegalArgumentException("'color' must be a list of three numbers");
        }
        double[] c = new double[3];
        for (int i = 0; i < 3; i++) {
            JsonElement x = e.getAsJsonArray().get(i);
            if (!x.isJsonPrimitive() || !x.getAsJsonPrimitive().isNumber()) {
                throw new IllegalArgumentException("'color' must be a list of three numbers");
            }
            c[i] = x.getAsDouble();
        }
        return c;
    }

    private static String string(JsonObject o, String key) {
        JsonElement e = o.get(key);
        return e != null && e.isJsonPrimitive() ? e.getAsString() : null;
    }

    private static JsonElement parse(Path file) throws IOException {
        String notFile = VolumeIO.notAFile(file);
        if (notFile != null && java.nio.file.Files.exists(file)) {
            throw new FileFormatException(file, notFile);
        }
        try (Reader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            return JsonParser.parseReader(r);
        } catch (NoSuchFileException e) {
            throw new FileFormatException(file, "no such file", e);
        } catch (java.nio.file.AccessDeniedException e) {
            throw new FileFormatException(file, "permission denied", e);
        } catch (JsonParseException e) {
            String msg = String.valueOf(e.getCause() != null ? e.getCause().getMessage() : e.getMessage());
            java.util.regex.Matcher where = java.util.regex.Pattern.compile("line (\\d+) column (\\d+)").matcher(msg);
            throw new FileFormatException(file, "not valid JSON" + (where.find() ? " (line " + where.group(1) + ", column " + where.group(2) + ")" : ""), e);
        } catch (java.nio.charset.MalformedInputException e) {
            throw new FileFormatException(file, "not a UTF-8 text file", e);
        }
    }

    private static Gson gson() {
        return new GsonBuilder().setPrettyPrinting().create();
    }
}
