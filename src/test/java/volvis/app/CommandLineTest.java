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

    @Test
    void infoJsonIsRightForEverySharedFld() throws Exception {
        Path dir = TestData.dataset("fld");
        JsonObject expected = TestData.expected();
        try (Stream<Path> files = Files.list(dir)) {
            for (Path f : files.filter(p -> p.toString().endsWith(".fld")).sorted().toList()) {
                Run r = run("info", f.toString(), "--json");
                assertEquals(0, r.code(), r.err());
                JsonObject o = JsonParser.parseString(r.out()).getAsJsonObject();
                JsonObject e = expected.getAsJsonObject("fld/" + f.getFileName());
                assertEquals(e.get("dims"), o.get("dims"), f.toString());
                JsonArray sp = o.getAsJsonArray("spacing");
                for (int a = 0; a < 3; a++) {
                    assertEquals(e.getAsJsonArray("spacing").get(a).getAsDouble(), sp.get(a).getAsDouble(), 1e-9);
                }
                JsonObject field = o.getAsJsonArray("fields").get(0).getAsJsonObject();
                JsonObject ef = e.getAsJsonObject("fields").getAsJsonObject("(single)");
                assertEquals(ef.get("type").getAsString(), field.get("type").getAsString());
                assertEquals(ef.get("min").getAsDouble(), field.get("min").getAsDouble(), 1e-6);
                assertEquals(ef.get("max").getAsDouble(), field.get("max").getAsDouble(), 1e-6);
                assertTrue(field.has("name"));
                assertEquals(3, o.getAsJsonArray("origin").size());
            }
        }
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
