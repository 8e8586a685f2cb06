package volvis.app;

import com.google.gson.GsonBuilder;
import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import volvis.io.Dataset;
import volvis.io.FieldInfo;
import volvis.io.LoadProgress;
import volvis.io.VolumeIO;
import volvis.volume.Grid;
import volvis.volume.Volume;

/**
 * Facts about a dataset. A field's min and max are over every step: info reads each field of each
 * step once (a long series takes as long as reading it whole, one step in memory at a time).
 */
@Command(name = "info", mixinStandardHelpOptions = true, version = "VolVis 0.1",
        description = "Print dims, spacing, origin, direction, fields (type, min, max over all steps, and how many values are NaN or infinite where any are) and time steps of a dataset.")
final class InfoCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "FILE", description = "A volume file, a .pvd collection, or a folder or glob of numbered files.")
    Path file;

    @Option(names = "--json", description = "One JSON object: dims, spacing, origin, direction, format, fields, timeSteps, times.")
    boolean json;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        Dataset d = VolumeIO.open(file);
        Grid g = d.grid();
        int n = d.fields().size();
        double[] min = new double[n];
        double[] max = new double[n];
        // per field, the values that are NaN or infinite (a double past a float's range among them), and all values
        long[] nonFinite = new long[n];
        long[] values = new long[n];
        for (int i = 0; i < n; i++) {
            min[i] = Double.POSITIVE_INFINITY;
            max[i] = Double.NEGATIVE_INFINITY;
            for (int s = 0; s < d.steps(); s++) {
                Volume v = d.read(d.fields().get(i).name(), s, LoadProgress.NONE);
                nonFinite[i] += v.nonFiniteCount();
                values[i] += v.voxelCount();
                if (v.nonFiniteCount() < v.voxelCount()) {
                    min[i] = Math.min(min[i], v.min());
                    max[i] = Math.max(max[i], v.max());
                }
            }
        }
        PrintWriter out = spec.commandLine().getOut();
        if (json) {
            JsonObject o = new JsonObject();
            o.addProperty("format", d.format());
            o.add("dims", array(g.nx(), g.ny(), g.nz()));
            o.add("spacing", array(g.spacing()));
            o.add("origin", array(g.origin()));
            o.add("direction", array(g.direction()));
            JsonArray fields = new JsonArray();
            for (int i = 0; i < n; i++) {
                FieldInfo fi = d.fields().get(i);
                JsonObject f = new JsonObject();
                f.addProperty("name", fi.name());
                f.addProperty("type", fi.type().label());
                // null where no value is finite: the keys stay, as scripts read them
                f.addProperty("min", nonFinite[i] < values[i] ? min[i] : null);
                f.addProperty("max", nonFinite[i] < values[i] ? max[i] : null);
                f.addProperty("nonFinite", nonFinite[i]);
                fields.add(f);
            }
            o.add("fields", fields);
            o.addProperty("timeSteps", d.steps());
            o.add("times", array(d.times()));
            out.println(new GsonBuilder().setPrettyPrinting().serializeNulls().create().toJson(o));
        } else {
            out.printf(Locale.ROOT, "file:       %s%n", file);
            out.printf(Locale.ROOT, "format:     %s%n", d.format());
            out.printf(Locale.ROOT, "dims:       %d x %d x %d%n", g.nx(), g.ny(), g.nz());
            out.printf(Locale.ROOT, "spacing:    %s%n", nums(g.spacing()));
            out.printf(Locale.ROOT, "origin:     %s%n", nums(g.origin()));
            out.printf(Locale.ROOT, "direction:  %s%n", g.isAxisAligned() ? "axis aligned (identity)" : nums(g.direction()));
            out.printf(Locale.ROOT, "time steps: %d%n", d.steps());
            if (d.steps() > 1) {
                double[] t = d.times();
                for (int s = 0; s < t.length; s++) {
                    out.printf(Locale.ROOT, "  step %d: time %s%n", s, num(t[s]));
                }
            }
            out.printf(Locale.ROOT, "fields%s:%n", d.steps() > 1 ? " (min and max over all steps)" : "");
            for (int i = 0; i < n; i++) {
                FieldInfo fi = d.fields().get(i);
                if (nonFinite[i] == values[i]) {
                    out.printf(Locale.ROOT, "  %s: %s, no finite values (all %d NaN or infinite)%n", fi.name(), fi.type().label(), values[i]);
                } else {
                    out.printf(Locale.ROOT, "  %s: %s, min %s, max %s%s%n", fi.name(), fi.type().label(), num(min[i]), num(max[i]),
                            nonFinite[i] > 0 ? String.format(Locale.ROOT, " (%d of %d values NaN or infinite)", nonFinite[i], values[i]) : "");
                }
            }
        }
        out.flush();
        return 0;
    }

    /**
     * {@code d} for a reader: a whole number as such; a value a float holds exactly (the values) in the shortest form that
     * reads back as that float (1.0000001 and 1 stay apart); others to 12 significant digits, so that a spacing of
     * (max_ext − min_ext) / (n − 1) reads 3.2, not 3.1999999999999997. No trailing zeros. {@code --json} keeps every digit.
     */
    static String num(double d) {
        if (d == Math.rint(d) && Math.abs(d) < 1e15) {
            return Long.toString((long) d);
        }
        if (!Double.isFinite(d)) {
            return Double.toString(d);
        }
        java.math.BigDecimal b = (d == (float) d ? new java.math.BigDecimal(Float.toString((float) d))
                : new java.math.BigDecimal(d).round(new java.math.MathContext(12))).stripTrailingZeros();
        double m = Math.abs(d);
        return m >= 1e-6 && m < 1e15 ? b.toPlainString() : b.toString();
    }

    private static String nums(double[] v) {
        StringBuilder b = new StringBuilder();
        for (double d : v) {
            if (b.length() > 0) {
                b.append(' ');
            }
            b.append(num(d));
        }
        return b.toString();
    }

    private static JsonArray array(int... xs) {
        JsonArray a = new JsonArray();
        for (int x : xs) {
            a.add(x);
        }
        return a;
    }

    private static JsonArray array(double... xs) {
        JsonArray a = new JsonArray();
        for (double x : xs) {
            a.add(x);
        }
        return a;
    }
}
