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
import volvis.io.VolumeIO;
import volvis.volume.Volume;

@Command(name = "info", description = "Print dims, spacing, origin and fields (type, min, max) of a volume file.")
final class InfoCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "FILE")
    Path file;

    @Option(names = "--json", description = "One JSON object: dims, spacing, origin, fields.")
    boolean json;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        Volume v = VolumeIO.read(file);
        PrintWriter out = spec.commandLine().getOut();
        if (json) {
            JsonObject o = new JsonObject();
            o.add("dims", array(v.nx(), v.ny(), v.nz()));
            o.add("spacing", array(v.spacing()));
            o.add("origin", array(v.origin()));
            JsonArray fields = new JsonArray();
            JsonObject f = new JsonObject();
            f.addProperty("name", v.name());
            f.addProperty("type", v.type().label());
            f.addProperty("min", v.min());
            f.addProperty("max", v.max());
            fields.add(f);
            o.add("fields", fields);
            o.addProperty("timeSteps", 1);
            out.println(new GsonBuilder().setPrettyPrinting().create().toJson(o));
        } else {
            double[] s = v.spacing();
            double[] or = v.origin();
            out.printf(Locale.ROOT, "file:       %s%n", file);
            out.printf(Locale.ROOT, "dims:       %d x %d x %d%n", v.nx(), v.ny(), v.nz());
            out.printf(Locale.ROOT, "spacing:    %s %s %s%n", num(s[0]), num(s[1]), num(s[2]));
            out.printf(Locale.ROOT, "origin:     %s %s %s%n", num(or[0]), num(or[1]), num(or[2]));
            out.printf(Locale.ROOT, "time steps: 1%n");
            out.printf(Locale.ROOT, "fields:%n");
            out.printf(Locale.ROOT, "  %s: %s, min %s, max %s%n", v.name(), v.type().label(), num(v.min()), num(v.max()));
        }
        out.flush();
        return 0;
    }

    private static String num(double d) {
        return d == Math.rint(d) && Math.abs(d) < 1e15 ? Long.toString((long) d) : String.format(Locale.ROOT, "%.6g", d);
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
