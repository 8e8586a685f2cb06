package volvis.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.TestData;

class CommandLineTest {
    @TempDir
    Path tmp;

    record Run(int code, String out, String err) {
    }

    static Run run(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
        return new Run(code, out.toString(), err.toString());
    }

    /**
     * {@code info --json} for every file of the shared datasets against expected.json (VTK's readers),
     * field by field. VTK's NIfTI reader keeps the sform apart and reports origin 0; we put the sform
     * into the grid, so NIfTI origins are checked by the reader's own test instead.
     */
    @Test
    void infoJsonIsRightForEverySharedFile() throws Exception {
        JsonObject expected = TestData.expected();
        int checked = 0;
        for (String key : expected.keySet()) {
            Path f = TestData.dataset(key);
            Run r = run("info", f.toString(), "--json");
            assertEquals(0, r.code(), key + ": " + r.err());
            JsonObject o = JsonParser.parseString(r.out()).getAsJsonObject();
            JsonObject e = expected.getAsJsonObject(key);
            assertEquals(e.get("format").getAsString(), o.get("format").getAsString(), key);
            assertEquals(e.get("dims"), o.get("dims"), key);
            for (int a = 0; a < 3; a++) {
                assertEquals(e.getAsJsonArray("spacing").get(a).getAsDouble(), o.getAsJsonArray("spacing").get(a).getAsDouble(), 1e-9, key);
                if (e.has("origin") && !key.startsWith("nifti/")) {
                    assertEquals(e.getAsJsonArray("origin").get(a).getAsDouble(), o.getAsJsonArray("origin").get(a).getAsDouble(), 1e-6, key);
                }
            }
            assertEquals(9, o.getAsJsonArray("direction").size(), key);
            int steps = e.has("steps") ? e.get("steps").getAsInt() : 1;
            assertEquals(steps, o.get("timeSteps").getAsInt(), key);
            assertEquals(steps, o.getAsJsonArray("times").size(), key);
            if (e.has("times")) {
                for (int s = 0; s < steps; s++) {
                    assertEquals(e.getAsJsonArray("times").get(s).getAsDouble(), o.getAsJsonArray("times").get(s).getAsDouble(), 0, key);
                }
            }
            JsonArray fields = o.getAsJsonArray("fields");
            for (var fe : e.getAsJsonObject("fields").entrySet()) {
                JsonObject ef = fe.getValue().getAsJsonObject();
                JsonObject field = null;
                for (var x : fields) {
                    if (fe.getKey().equals("(single)") || x.getAsJsonObject().get("name").getAsString().equals(fe.getKey())) {
                        field = x.getAsJsonObject();
                        break;
                    }
                }
                assertTrue(field != null, key + " lists field " + fe.getKey());
                String type = field.get("type").getAsString();
                volvis.volume.DataType t = java.util.Arrays.stream(volvis.volume.DataType.values())
                        .filter(d -> d.label().equals(type)).findFirst().orElseThrow();
                String want = ef.get("type").getAsString();
                // a series' entry gives the types as float for every field; its steps' entries give them exactly
                if (!key.endsWith(".pvd")) {
                    assertEquals(want, key.startsWith("fld/") ? t.label() : t.cName(), key + " " + fe.getKey() + " type");
                }
                double min = ef.get("min").getAsDouble();
                double max = ef.get("max").getAsDouble();
                assertEquals(min, field.get("min").getAsDouble(), 1e-6 * Math.max(1, Math.abs(min)), key + " " + fe.getKey() + " min");
                assertEquals(max, field.get("max").getAsDouble(), 1e-6 * Math.max(1, Math.abs(max)), key + " " + fe.getKey() + " max");
            }
            checked++;
        }
        assertEquals(31, checked, "every file of expected.json");
    }

    @Test
    void infoOfABadFileIsOneLineAndExitOne() throws Exception {
        Path bad = Files.writeString(tmp.resolve("bad.fld"), "# AVS field file\nndim=3\ndim1=x\n\f\f");
        Run r = run("info", bad.toString());
        assertEquals(1, r.code());
        assertEquals("volvis: " + bad + ": dim1=x is not a whole number\n", r.err());
    }

    @Test
    void badArgumentsExitTwo() {
        assertEquals(2, run("render").code());
        assertEquals(2, run("info", "--nope", "x.fld").code());
        Run r = run("render", "datasets/shepp-logan-128.fld", "--out", tmp.resolve("x.png").toString(), "--mode", "xray");
        assertEquals(2, r.code());
        assertEquals("volvis: unknown mode 'xray' (slicer, mip, composite, tf2d)\n", r.err());
    }

    @Test
    void renderWritesAPngOfTheRequestedSize() throws Exception {
        Path png = tmp.resolve("out.png");
        Run r = run("render", "datasets/shepp-logan-128.fld", "--out", png.toString(), "--size", "64", "--mode", "mip");
        assertEquals(0, r.code(), r.err());
        BufferedImage img = ImageIO.read(png.toFile());
        assertEquals(64, img.getWidth());
        assertEquals(64, img.getHeight());
        assertEquals(0xFF000000, img.getRGB(0, 0), "corner is background");
        assertTrue((img.getRGB(32, 32) & 0xFF) > 50, "centre shows the head");
    }

    @Test
    void benchPrintsTheContractLineLast() {
        Run r = run("bench", "datasets/shepp-logan-128.fld", "--frames", "3", "--size", "32", "--threads", "2");
        assertEquals(0, r.code(), r.err());
        String[] lines = r.out().strip().split("\n");
        assertTrue(lines[lines.length - 1].matches("median_ms=\\d+\\.\\d min_ms=\\d+\\.\\d frames=3 threads=2"), lines[lines.length - 1]);
    }

    @Test
    void figureLaysOutOneRowPerFileAndOneColumnPerMode() throws Exception {
        Path png = tmp.resolve("grid.png");
        Run r = run("figure", "datasets/shepp-logan-128.fld", "datasets/marschner-lobb-41.fld", "--modes", "slicer,mip,composite",
                "--size", "64", "--out", png.toString());
        assertEquals(0, r.code(), r.err());
        BufferedImage img = ImageIO.read(png.toFile());
        int label = 18;
        assertEquals(label * 8 + 3 * 64, img.getWidth());
        assertEquals(label + 2 * 64, img.getHeight());
        // the MIP cell of the phantom row shows the bright core at its centre
        assertTrue((img.getRGB(label * 8 + 64 + 32, label + 32) & 0xFF) > 100);
        assertEquals(2, run("figure", "datasets/shepp-logan-128.fld", "--modes", "xray", "--out", png.toString()).code());
    }
}
