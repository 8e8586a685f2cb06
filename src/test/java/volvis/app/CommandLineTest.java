package volvis.app;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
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
     * The command line's scene makes the 2D function's default (a pass over the joint histogram) only for the mode
     * that colours by it; every mode that needs the gradient still gets it.
     */
    @Test
    void theSceneHasThe2DDefaultOnlyWhenTheModeColoursByIt() throws Exception {
        Path file = tmp.resolve("head.fld");
        volvis.io.AvsWriter.write(volvis.volume.Phantoms.sheppLoganHead(24), file, "test");
        for (volvis.render.RenderMode mode : volvis.render.RenderMode.values()) {
            volvis.render.RenderSettings s = volvis.render.RenderSettings.builder().mode(mode).shading(true).build();
            volvis.render.Scene scene = RenderOptions.loadScene(file, null, 0, null, null, s);
            boolean twoD = mode.definition().colouring() == volvis.render.ModeDefinition.Colouring.TRANSFER_FUNCTION_2D;
            assertEquals(twoD ? 1 : 0, scene.transferFunction2D().widgets().size(), mode.label());
            assertEquals(s.needsGradient(), scene.gradient() != null, mode.label());
        }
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

    private static java.util.List<String[]> modesAtSizes(String[] sizes, String[] modes) {
        java.util.List<String[]> all = new java.util.ArrayList<>();
        for (String size : sizes) {
            for (String mode : modes) {
                all.add(new String[] {size, mode});
            }
        }
        return all;
    }

    /** A line or a point of voxels renders empty in every mode; render and bench say so in a line, and a sheet draws without it. */
    @Test
    void aLineOfVoxelsRendersEmptyAndSaysSoWhereASheetDraws() throws Exception {
        String header = "NRRD0004\ntype: float\ndimension: 3\nencoding: ascii\n";
        Path line = Files.writeString(tmp.resolve("line.nrrd"), header + "sizes: 1 1 6\n\n1 2 3 4 5 6\n");
        Path across = Files.writeString(tmp.resolve("across.nrrd"), header + "sizes: 6 1 1\n\n1 2 3 4 5 6\n");
        Path point = Files.writeString(tmp.resolve("point.nrrd"), header + "sizes: 1 1 1\n\n5\n");
        Path sheet = Files.writeString(tmp.resolve("sheet.nrrd"), header + "sizes: 3 2 1\n\n1 2 3 4 5 6\n");
        // an odd size too: its middle row of rays lies in a plane through the volume's centre, and so meets a line there
        for (String[] sizeAndMode : modesAtSizes(new String[] {"48", "49"}, new String[] {"composite", "mip", "slicer", "tf2d", "iso"})) {
            String size = sizeAndMode[0];
            String mode = sizeAndMode[1];
            for (Path p : new Path[] {line, across, point, sheet}) {
                Path png = tmp.resolve(p.getFileName() + "-" + mode + "-" + size + ".png");
                Run r = run("render", p.toString(), "--mode", mode, "--size", size, "--out", png.toString());
                assertEquals(0, r.code(), r.err());
                java.awt.image.BufferedImage img = javax.imageio.ImageIO.read(png.toFile());
                int lit = 0;
                for (int y = 0; y < img.getHeight(); y++) {
                    for (int x = 0; x < img.getWidth(); x++) {
                        lit += (img.getRGB(x, y) & 0xFFFFFF) != 0 ? 1 : 0;
                    }
                }
                String why = volvis.io.VolumeIO.open(p).readDefault(volvis.io.LoadProgress.NONE).nothingToDraw();
                if (p == sheet) {
                    assertEquals("", r.err(), mode);
                    if (!mode.equals("iso") && !mode.equals("tf2d")) {
                        // (a sheet's single sample per ray crosses no isosurface, and the 2D default needs a gradient across it)
                        assertTrue(lit > 0, "the sheet draws in " + mode);
                    }
                } else {
                    assertEquals("volvis: " + p + ": " + why + "\n", r.err(), mode);
                    assertEquals(0, lit, p.getFileName() + " in " + mode + " is empty, as the warning says");
                }
            }
        }
        Run b = run("bench", line.toString(), "--size", "16", "--frames", "1");
        assertEquals(0, b.code(), b.err());
        assertTrue(b.err().startsWith("volvis: " + line + ": 1 x 1 x 6 voxels is a line"), b.err());
        // figure: once per input, however many of its cells are drawn
        Run f = run("figure", line.toString(), sheet.toString(), "--modes", "mip,slicer", "--size", "32", "--out", tmp.resolve("fig.png").toString());
        assertEquals(0, f.code(), f.err());
        assertEquals("volvis: " + line + ": " + volvis.io.VolumeIO.open(line).readDefault(volvis.io.LoadProgress.NONE).nothingToDraw() + "\n", f.err());
    }

    /**
     * --shading in a mode it cannot light says so on stderr and renders the unlit image (exit 0), and says nothing where
     * it lights or where the mode is lit anyway; figure refuses a mode word that asks for it (exit 2).
     */
    @Test
    void shadingAModeThatIsNotLitIsSaidNotSilentlyDropped() throws Exception {
        String head = "datasets/shepp-logan-128.fld";
        Path png = tmp.resolve("s.png");
        Run mip = run("render", head, "--mode", "mip", "--shading", "--size", "16", "--out", png.toString());
        assertEquals(0, mip.code(), mip.err());
        assertEquals("volvis: --shading does nothing in mip: it lights composite and tf2d\n", mip.err());
        for (String lit : new String[] {"composite", "iso"}) {
            Run r = run("render", head, "--mode", lit, "--shading", "--size", "16", "--out", png.toString());
            assertEquals(0, r.code(), r.err());
            assertEquals("", r.err(), lit);
        }
        Run fig = run("figure", head, "--modes", "composite+shading,mip+shading", "--size", "16", "--out", tmp.resolve("f.png").toString());
        assertEquals(2, fig.code(), fig.err());
        assertEquals("volvis: --modes: mip+shading: mip is not lit; +shading is for composite and tf2d\n", fig.err());
        assertFalse(Files.exists(tmp.resolve("f.png")));
    }

    /** --legend in a mode that colours through its transfer function says so on stderr; where it draws, nothing is said. */
    @Test
    void aLegendAskedForInAModeWithoutAColourMapIsSaidNotSilentlyDropped() throws Exception {
        String head = "datasets/shepp-logan-128.fld";
        Path png = tmp.resolve("l.png");
        Run comp = run("render", head, "--mode", "composite", "--legend", "--size", "16", "--out", png.toString());
        assertEquals(0, comp.code(), comp.err());
        assertEquals("volvis: --legend does nothing in composite, which colours through its transfer function: a legend is drawn for"
                + " slicer, mip, minip and average\n", comp.err());
        Run mip = run("render", head, "--mode", "mip", "--legend", "--size", "16", "--out", png.toString());
        assertEquals(0, mip.code(), mip.err());
        assertEquals("", mip.err());
        Run quiet = run("render", head, "--mode", "composite", "--size", "16", "--out", png.toString());
        assertEquals("", quiet.err(), "no legend asked for: nothing said");
    }

    /**
     * info's text gives a spacing an AVS file's extents divide into 3.1999999999999997 as 3.2 (headsq's), a float value to
     * its own precision, and --json every digit.
     */
    @Test
    void infoTextGivesNumbersToTheirPrecisionNotTheirLastBinaryDigit() throws Exception {
        double spacing = (0.0 + 201.6) / 63;
        assertNotEquals(3.2, spacing, "the case: the division does not give 3.2 exactly");
        Path f = tmp.resolve("extents.fld");
        byte[] head = ("# AVS field file\nndim=3\ndim1=64\ndim2=2\ndim3=2\nnspace=3\nveclen=1\ndata=byte\nfield=uniform\n"
                + "min_ext=0 0 0\nmax_ext=201.6 1 1\n\f\f").getBytes(java.nio.charset.StandardCharsets.US_ASCII);
        byte[] file = java.util.Arrays.copyOf(head, head.length + 64 * 2 * 2);
        file[head.length + 5] = 1;
        Files.write(f, file);
        Run r = run("info", f.toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("spacing:    3.2 1 1\n"), r.out());
        JsonObject o = JsonParser.parseString(run("info", f.toString(), "--json").out()).getAsJsonObject();
        assertEquals(spacing, o.getAsJsonArray("spacing").get(0).getAsDouble(), 0, "the JSON keeps every digit");
        assertEquals("0.1", InfoCommand.num(0.1f));
        // two floats a digit apart stay apart
        assertEquals("1.0000001", InfoCommand.num(Math.nextUp(1f)));
        assertEquals("0.333333333333", InfoCommand.num(1.0 / 3));
        assertEquals("-2.5", InfoCommand.num(-2.5));
        assertEquals("1E-20", InfoCommand.num(1e-20));
        assertEquals("NaN", InfoCommand.num(Double.NaN));
    }

    /** --window sets the values at the colour map's ends (the slicer's image changes with it); a bad one exits 2, named. */
    @Test
    void aWindowGivenOnTheCommandLineWindowsTheImageAndABadOneIsABadArgument() throws Exception {
        String head = "datasets/shepp-logan-128.fld";
        Path auto = tmp.resolve("auto.png");
        Path narrow = tmp.resolve("narrow.png");
        assertEquals(0, run("render", head, "--mode", "slicer", "--size", "32", "--out", auto.toString()).code());
        Run r = run("render", head, "--mode", "slicer", "--size", "32", "--window", "200, 400", "--out", narrow.toString());
        assertEquals(0, r.code(), r.err());
        assertFalse(java.util.Arrays.equals(Files.readAllBytes(auto), Files.readAllBytes(narrow)), "the window changes the image");
        for (String bad : new String[] {"1", "2,1", "1,1", "a,b", "0,Infinity", "1,2,3", "-1e40,1e40", "1e39,1e40", "-3e38,3e38"}) {
            Run b = run("render", head, "--mode", "slicer", "--size", "32", "--window", bad, "--out", tmp.resolve("b.png").toString());
            assertEquals(2, b.code(), bad);
            assertEquals("volvis: --window must be two numbers LO,HI within a float's range, LO below HI: " + bad + "\n", b.err(), bad);
        }
        // where nothing uses a window, stderr says so: a mode without a colour map, or the transfer function's colours
        Run comp = run("render", head, "--mode", "composite", "--size", "16", "--window", "0,100", "--out", tmp.resolve("c.png").toString());
        assertEquals(0, comp.code(), comp.err());
        assertEquals("volvis: --window does nothing in composite, which colours through its transfer function: a window is for the"
                + " colour maps of slicer, mip, minip and average\n", comp.err());
        Run tf = run("render", head, "--mode", "slicer", "--colormap", "tf", "--size", "16", "--window", "0,100", "--out",
                tmp.resolve("t.png").toString());
        assertEquals("volvis: --window does nothing in slicer with --colormap tf, which colours through its transfer function: a window"
                + " is for the colour maps of slicer, mip, minip and average\n", tf.err());
    }

    @Test
    void infoOfABadFileIsOneLineAndExitOne() throws Exception {
        Path bad = Files.writeString(tmp.resolve("bad.fld"), "# AVS field file\nndim=3\ndim1=x\n\f\f");
        Run r = run("info", bad.toString());
        assertEquals(1, r.code());
        assertEquals("volvis: " + bad + ": dim1=x is not a whole number\n", r.err());
    }

    @Test
    void infoCountsNaNAndInfinitiesAndAFieldOfNoneButThemDrawsAsBackground() throws Exception {
        String header = "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nencoding: ascii\n\n";
        Path mixed = Files.writeString(tmp.resolve("mixed.nrrd"), header + "1 nan 3 4 inf 6 7 8\n");
        Path none = Files.writeString(tmp.resolve("none.nrrd"), header + "nan nan inf -inf nan nan nan nan\n");
        assertTrue(run("info", mixed.toString()).out().contains("ImageScalars: float, min 1, max 8 (2 of 8 values NaN or infinite)\n"));
        assertTrue(run("info", none.toString()).out().contains("ImageScalars: float, no finite values (all 8 NaN or infinite)\n"));
        JsonObject field = JsonParser.parseString(run("info", none.toString(), "--json").out()).getAsJsonObject()
                .getAsJsonArray("fields").get(0).getAsJsonObject();
        assertEquals(8, field.get("nonFinite").getAsLong());
        assertTrue(field.get("min").isJsonNull() && field.get("max").isJsonNull(), "no min or max, the keys kept: " + field);
        JsonObject some = JsonParser.parseString(run("info", mixed.toString(), "--json").out()).getAsJsonObject()
                .getAsJsonArray("fields").get(0).getAsJsonObject();
        assertEquals(1, some.get("min").getAsDouble());
        assertEquals(8, some.get("max").getAsDouble());
        assertEquals(2, some.get("nonFinite").getAsLong());
        // every mode draws background, not the constant the NaNs were replaced by (a white box before)
        for (String mode : new String[] {"mip", "minip", "average", "composite", "slicer", "tf2d"}) {
            Path png = tmp.resolve("none-" + mode + ".png");
            Run r = run("render", none.toString(), "--out", png.toString(), "--size", "32", "--mode", mode);
            assertEquals(0, r.code(), mode + ": " + r.err());
            BufferedImage img = ImageIO.read(png.toFile());
            for (int y = 0; y < 32; y++) {
                for (int x = 0; x < 32; x++) {
                    assertEquals(0, img.getRGB(x, y) & 0xFFFFFF, mode + " at " + x + ", " + y);
                }
            }
        }
    }

    @Test
    void badArgumentsExitTwo() {
        assertEquals(2, run("render").code());
        assertEquals(2, run("info", "--nope", "x.fld").code());
        Run r = run("render", "datasets/shepp-logan-128.fld", "--out", tmp.resolve("x.png").toString(), "--mode", "xray");
        assertEquals(2, r.code());
        assertEquals("volvis: unknown mode 'xray' (" + String.join(", ", volvis.render.RenderMode.labels()) + ")\n", r.err());
        assertTrue(volvis.render.RenderMode.labels().containsAll(java.util.List.of("slicer", "mip", "composite", "tf2d")));
        // picocli's own errors are one line too, with where to look
        Run unknown = run("info", "--nope", "x.fld");
        assertEquals(1, unknown.err().lines().count(), unknown.err());
        assertTrue(unknown.err().startsWith("volvis: Unknown option: '--nope' (see 'volvis info --help')"), unknown.err());
    }

    @Test
    void valuesNoRenderCanUseAndFieldsOrStepsTheFileLacksExitTwoBeforeRendering() {
        // (a figure's cell whose input lacks its field or step says so in the grid instead: see below)
        String f = "datasets/shepp-logan-128.fld";
        String png = tmp.resolve("x.png").toString();
        String[][] bad = {
            {"render", "--step", "Infinity", "volvis: --step must be a finite number of world units, 0 for half the smallest spacing: Infinity"},
            {"render", "--threads", "100000", "volvis: --threads must lie in 0..256 (0: all cores): 100000"},
            {"bench", "--frames", "2000000000", "volvis: --frames must lie in 1..1000000: 2000000000"},
            {"bench", "--warmup", "2000000000", "volvis: --warmup must lie in 1..1000000: 2000000000"},
            {"render", "--time", "5", "volvis: " + f + ": no time step 5 (steps 0 to 0)"},
            {"render", "--field", "nope", "volvis: " + f + ": no field 'nope' (fields: shepp-logan)"},
            {"figure", "--jitter", "2", "volvis: --jitter must lie in [0, 1]: 2.0"},
        };
        for (String[] b : bad) {
            Run r = b[0].equals("bench") ? run(b[0], f, b[1], b[2]) : run(b[0], f, "--out", png, "--size", "32", b[1], b[2]);
            assertEquals(2, r.code(), String.join(" ", b));
            assertEquals(b[3] + "\n", r.err());
            assertFalse(Files.exists(tmp.resolve("x.png")), "nothing written for " + String.join(" ", b));
        }
        // a step too small for the file's volume is a bad argument too, and names the file
        for (String command : new String[] {"render", "bench", "figure"}) {
            Run r = command.equals("bench") ? run(command, f, "--step", "0.0001", "--frames", "1")
                    : command.equals("figure") ? run(command, f, "--out", png, "--size", "32", "--step", "0.0001", "--rows", "modes",
                            "--cols", "inputs", "--modes", "mip,composite")
                    : run(command, f, "--out", png, "--size", "32", "--step", "0.0001");
            assertEquals(2, r.code(), command);
            assertTrue(r.err().startsWith("volvis: " + f + ": step 0.000100 is too small for the volume"), r.err());
            assertEquals(1, r.err().lines().count(), r.err());
            assertFalse(Files.exists(tmp.resolve("x.png")));
        }
    }

    @Test
    void isosurfacesCropAndClipOnTheCommandLineAndTheirBadValues() throws Exception {
        Path png = tmp.resolve("iso.png");
        Run ok = run("render", "datasets/shepp-logan-128.fld", "--out", png.toString(), "--size", "48", "--mode", "iso",
                "--iso", "0.2:#ff8000:0.5,0.5");
        assertEquals(0, ok.code(), ok.err());
        BufferedImage img = ImageIO.read(png.toFile());
        assertTrue((img.getRGB(24, 24) & 0xFF0000) > 0, "the surface shows at the centre");
        String[][] bad = {
            {"--iso", "abc", "--iso value must be a number, not 'abc'"},
            {"--iso", "1:red", "--iso colour must be #RRGGBB, not 'red'"},
            {"--iso", "1:#ffffff:2", "--iso opacity must lie in [0, 1]: 2"},
            {"--crop", "0,1,0,1", "--crop takes 6 numbers x0,x1,y0,y1,z0,z1, not '0,1,0,1'"},
            {"--crop", "0,0.5,0,1,0,x", "--crop z1 must be a number, not 'x'"},
            {"--crop", "0.6,0.5,0,1,0,1", "--crop: the crop box's x range must satisfy 0 <= x0 < x1 <= 1: 0.6, 0.5"},
            {"--clip", "0,0,0,1", "--clip: the clipping plane's normal must be a finite non-zero vector: 0.0, 0.0, 0.0"},
            {"--clip", "1,0,0", "--clip takes 4 numbers nx,ny,nz,d, not '1,0,0'"},
            {"--azimuth", "NaN", "--azimuth must be a finite number of degrees: NaN"},
            {"--elevation", "-Infinity", "--elevation must be a finite number of degrees: -Infinity"},
        };
        for (String command : new String[] {"render", "figure"}) {
            for (String[] b : bad) {
                Run r = run(command, "datasets/shepp-logan-128.fld", "--out", tmp.resolve("x.png").toString(), b[0], b[1]);
                assertEquals(2, r.code(), command + " " + b[0] + " " + b[1]);
                assertEquals("volvis: " + b[2] + "\n", r.err());
            }
        }
    }

    @Test
    void everyFilterRendersFromTheCommandLineAndAnUnknownOneIsOneLine() throws Exception {
        for (String f : new String[] {"nearest", "trilinear", "cubic-bspline", "catmull-rom"}) {
            Path png = tmp.resolve(f + ".png");
            Run r = run("render", "datasets/marschner-lobb-41.fld", "--out", png.toString(), "--size", "32", "--mode", "mip",
                    "--interpolation", f);
            assertEquals(0, r.code(), r.err());
            assertTrue((ImageIO.read(png.toFile()).getRGB(16, 16) & 0xFF) > 50, f + ": the signal shows");
        }
        Run bad = run("render", "datasets/marschner-lobb-41.fld", "--out", tmp.resolve("x.png").toString(), "--interpolation", "cubic");
        assertEquals(2, bad.code());
        assertEquals("volvis: unknown interpolation 'cubic' (nearest, trilinear, cubic-bspline, catmull-rom)\n", bad.err());
        // figure too: a cubic filter changes the cells, an unknown one is the same line
        Path tri = tmp.resolve("fig-trilinear.png");
        Path cub = tmp.resolve("fig-cubic.png");
        for (String[] f : new String[][] {{"trilinear", tri.toString()}, {"cubic-bspline", cub.toString()}}) {
            Run r = run("figure", "datasets/marschner-lobb-41.fld", "--out", f[1], "--modes", "mip", "--size", "32", "--interpolation", f[0]);
            assertEquals(0, r.code(), r.err());
        }
        BufferedImage a = ImageIO.read(tri.toFile());
        BufferedImage b = ImageIO.read(cub.toFile());
        assertEquals(a.getWidth(), b.getWidth());
        boolean differ = false;
        for (int y = 0; y < a.getHeight() && !differ; y++) {
            for (int x = 0; x < a.getWidth() && !differ; x++) {
                differ = a.getRGB(x, y) != b.getRGB(x, y);
            }
        }
        assertTrue(differ, "figure's cells follow --interpolation");
        Run badFigure = run("figure", "datasets/marschner-lobb-41.fld", "--out", tmp.resolve("y.png").toString(), "--interpolation", "cubic");
        assertEquals(2, badFigure.code());
        assertEquals(bad.err(), badFigure.err());
    }

    @Test
    void theHelpOfRenderBenchAndFigureNamesEveryRegisteredMode() {
        for (String command : new String[] {"render", "bench", "figure"}) {
            Run r = run(command, "--help");
            assertEquals(0, r.code(), r.err());
            String help = r.out().replaceAll("\\s+", " ");
            assertTrue(help.contains(String.join(", ", volvis.render.RenderMode.labels())), command + " --help: " + help);
        }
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

    /** Pixels within 3 levels of {@code argb} in the lower right corner of {@code img}, where the legend goes (the head is not there). */
    private static int near(BufferedImage img, int argb) {
        int n = 0;
        for (int y = img.getHeight() * 2 / 5; y < img.getHeight(); y++) {
            for (int x = img.getWidth() * 4 / 5; x < img.getWidth(); x++) {
                int p = img.getRGB(x, y);
                boolean close = true;
                for (int sh = 0; sh < 24; sh += 8) {
                    close &= Math.abs((p >> sh & 0xFF) - (argb >> sh & 0xFF)) <= 3;
                }
                n += close ? 1 : 0;
            }
        }
        return n;
    }

    @Test
    void aColourMappedRenderCarriesItsLegendUnlessToldNot() throws Exception {
        Path png = tmp.resolve("mip.png");
        String[] base = {"render", "datasets/shepp-logan-128.fld", "--out", png.toString(), "--size", "200", "--mode", "mip"};
        Run r = run(concat(base, "--colormap", "viridis"));
        assertEquals(0, r.code(), r.err());
        BufferedImage img = ImageIO.read(png.toFile());
        int top = volvis.render.ColourMap.VIRIDIS.argb(1);
        int bottom = volvis.render.ColourMap.VIRIDIS.argb(0);
        // the bar: rows of the map's top (yellow) and foot (violet) in the lower right corner, over a black background
        assertTrue(near(img, top) >= 6, "the legend's head: " + near(img, top));
        assertTrue(near(img, bottom) >= 6, "the legend's foot: " + near(img, bottom));
        assertEquals(0, run(concat(base, "--colormap", "viridis", "--no-legend")).code());
        BufferedImage plain = ImageIO.read(png.toFile());
        assertEquals(0, near(plain, top), "no legend with --no-legend (the head's yellow nowhere in the corner)");
        // grey has no legend by default, and one when asked
        assertEquals(0, run(base).code());
        int[] corner = ImageIO.read(png.toFile()).getRGB(160, 150, 40, 50, null, 0, 40);
        assertTrue(java.util.Arrays.stream(corner).allMatch(p -> p == 0xFF000000), "grey: the corner stays background");
        assertEquals(0, run(concat(base, "--legend")).code());
        int[] legendCorner = ImageIO.read(png.toFile()).getRGB(160, 150, 40, 50, null, 0, 40);
        assertFalse(java.util.Arrays.stream(legendCorner).allMatch(p -> p == 0xFF000000), "grey with --legend: a bar and labels");
        Run bad = run(concat(base, "--colormap", "jet"));
        assertEquals(2, bad.code());
        assertEquals("volvis: unknown colour map 'jet' (grey, viridis, magma, cool-warm, tf)\n", bad.err());
        assertEquals(2, run(concat(base, "--colormap", "magma", "--colour")).code(), "--colour is --colormap tf");
    }

    private static String[] concat(String[] a, String... b) {
        String[] out = java.util.Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, out, a.length, b.length);
        return out;
    }

    @Test
    void benchPrintsTheContractLineLast() {
        Run r = run("bench", "datasets/shepp-logan-128.fld", "--frames", "3", "--size", "32", "--threads", "2");
        assertEquals(0, r.code(), r.err());
        String[] lines = r.out().strip().split("\n");
        assertTrue(lines[lines.length - 1].matches("median_ms=\\d+\\.\\d min_ms=\\d+\\.\\d frames=3 threads=2"), lines[lines.length - 1]);
        assertTrue(lines[lines.length - 2].matches("cpu_ms_per_frame=\\d+\\.\\d \\(the process's CPU time over the timed frames\\)"),
                lines[lines.length - 2]);
    }

    @Test
    void outputsThatCannotBeWrittenAndUnknownPresetsSayWhyInOneLine() throws Exception {
        String head = "datasets/shepp-logan-128.fld";
        // --out naming a folder: one line, and nothing on the process's own stderr (ImageIO printed a stack trace there)
        java.io.ByteArrayOutputStream processErr = new java.io.ByteArrayOutputStream();
        java.io.PrintStream saved = System.err;
        Run folder;
        System.setErr(new java.io.PrintStream(processErr, true, java.nio.charset.StandardCharsets.UTF_8));
        try {
            folder = run("render", head, "--size", "8", "--out", tmp.toString());
        } finally {
            System.setErr(saved);
        }
        assertEquals(1, folder.code());
        assertEquals("volvis: " + tmp + ": is a folder; give a file name for the image", folder.err().strip());
        assertEquals("", processErr.toString(java.nio.charset.StandardCharsets.UTF_8), "no stack trace");
        // generate into a file: the problem, not just the path
        Path file = Files.writeString(tmp.resolve("afile"), "x");
        Run gen = run("generate", file.toString());
        assertEquals(1, gen.code());
        assertEquals("volvis: " + file + ": already exists, and is not a folder", gen.err().strip());
        // a bare word that is no preset: a bad argument, with the names there are
        Run word = run("render", head, "--tf", "bogusname", "--size", "8", "--out", tmp.resolve("w.png").toString());
        assertEquals(2, word.code());
        assertTrue(word.err().strip().startsWith("volvis: --tf: no preset or file 'bogusname' (presets: ct-stent, "), word.err());
        assertTrue(word.err().contains("ct-bone"), word.err());
        assertEquals(1, word.err().strip().lines().count());
        // a figure none of whose cells can be drawn fails (exit 1, where render would say 2 of a field it lacks), and writes nothing
        Path fig = tmp.resolve("none.png");
        Run none = run("figure", head, "--field", "nosuch", "--size", "32", "--out", fig.toString());
        assertEquals(1, none.code());
        assertEquals("volvis: no cell could be drawn: " + head + ": no field 'nosuch' (fields: shepp-logan)", none.err().strip());
        assertFalse(Files.exists(fig));
    }

    /**
     * An input of a figure that cannot be opened draws its error in red in its own cells, the others' cells are drawn,
     * the figure is written (exit 0) and stderr says the fault once; the layout comes from the first input that opens.
     */
    @Test
    void aFigureDrawsAnInputThatCannotBeOpenedAsItsErrorAndSaysSo() throws Exception {
        String head = "datasets/shepp-logan-128.fld";
        Path missing = tmp.resolve("a very long folder name that cannot fit on one line of a cell/nothere.vti");
        Path fig = tmp.resolve("part.png");
        Run part = run("figure", missing.toString(), head, "--modes", "mip,composite", "--size", "64", "--out", fig.toString());
        assertEquals(0, part.code(), part.err());
        assertEquals(List.of("volvis: " + missing + ": no such file (drawn in red in its cells)"), part.err().strip().lines().toList());
        BufferedImage img = ImageIO.read(fig.toFile());
        // two rows (the inputs) of two columns (the modes), under a label row, right of the row labels
        int size = 64;
        int top = img.getHeight() - 2 * size;
        int left = img.getWidth() - 2 * size;
        for (int c = 0; c < 2; c++) {
            int red = 0;
            int lit = 0;
            for (int y = 0; y < size; y++) {
                for (int x = 0; x < size; x++) {
                    red += isErrorRed(img.getRGB(left + c * size + x, top + y)) ? 1 : 0;
                    int p = img.getRGB(left + c * size + x, top + size + y);
                    lit += ((p >> 16 & 0xff) + (p >> 8 & 0xff) + (p & 0xff)) > 90 ? 1 : 0;
                }
            }
            assertTrue(red > 20, "the missing input's cell " + c + " shows its error: " + red);
            assertTrue(lit > 200, "the phantom's cell " + c + " is drawn: " + lit);
        }
        // the long path wraps inside its cell (the text keeps 6 pixels from each side): none across the cells' border
        for (int y = 0; y < size; y++) {
            for (int x = size - 4; x < size + 4; x++) {
                assertFalse(isErrorRed(img.getRGB(left + x, top + y)), "text runs across the border at " + x + ", " + y);
            }
        }
        // no input opens: an error, nothing written
        Path none = tmp.resolve("none2.png");
        Run all = run("figure", missing.toString(), "--size", "32", "--out", none.toString());
        assertEquals(1, all.code());
        assertEquals("volvis: " + missing + ": no such file", all.err().strip());
        assertFalse(Files.exists(none));
    }

    /** An --out that names the input (or the same file by another path) is refused before the input is touched. */
    @Test
    void theImageNeverOverwritesItsInput() throws Exception {
        Path in = tmp.resolve("victim.fld");
        volvis.io.AvsWriter.write(volvis.volume.Phantoms.sheppLoganHead(16), in, "test");
        byte[] before = Files.readAllBytes(in);
        Path other = tmp.resolve("sub/../victim.fld");
        Files.createDirectories(tmp.resolve("sub"));
        Run r = run("render", in.toString(), "--size", "16", "--out", other.toString());
        assertEquals(2, r.code());
        assertEquals("volvis: --out " + other + " is the input " + in + ": the image would overwrite it", r.err().strip());
        Run f = run("figure", in.toString(), "--modes", "mip", "--size", "16", "--out", in.toString());
        assertEquals(2, f.code());
        assertTrue(f.err().startsWith("volvis: --out "), f.err());
        assertArrayEquals(before, Files.readAllBytes(in));
        // a new file beside it is written, and written again over itself (an older image is replaced)
        Path png = tmp.resolve("new.png");
        assertEquals(0, run("render", in.toString(), "--size", "16", "--out", png.toString()).code());
        assertEquals(0, run("render", in.toString(), "--size", "16", "--out", png.toString()).code());
        // nor any other file that is not an image: a header's separate data file, a preset
        Path raw = Files.write(tmp.resolve("head.raw"), new byte[8]);
        Path nhdr = Files.writeString(tmp.resolve("head.nhdr"),
                "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file: head.raw\n");
        Run data = run("render", nhdr.toString(), "--size", "16", "--out", raw.toString());
        assertEquals(2, data.code());
        assertEquals("volvis: --out " + raw + " exists and is not a PNG image: refusing to overwrite it", data.err().strip());
        assertArrayEquals(new byte[8], Files.readAllBytes(raw));
    }

    /** A lone argument that names a file that is not there says so, as any command would, not as an unknown command. */
    @Test
    void aMissingFileGivenAloneIsSaidToBeMissing() {
        Path missing = tmp.resolve("nothere.vti");
        Run r = run(missing.toString());
        assertEquals(1, r.code());
        assertEquals("volvis: " + missing + ": no such file", r.err().strip());
        // a glob is no missing file: main opens the window on it, and run, which opens no window, leaves it to picocli
        Run glob = run(tmp.resolve("step_*.vti").toString());
        assertEquals(2, glob.code(), glob.err());
        assertFalse(glob.err().contains("no such file"), glob.err());
        // a word that is neither a command nor a path is still an unknown command
        Run w = run("rendr");
        assertEquals(2, w.code());
        assertTrue(w.err().contains("rendr"), w.err());
    }

    /**
     * A frame refused for memory (the cubic filter's padded copy, in a small heap: a JVM of its own, since this one's heap
     * is large) names the file, as a load's refusal does. The volume (8 MB of floats) loads in 20 MB; the copy (17 MB) does not fit beside it.
     */
    @Test
    void aFrameRefusedForMemoryNamesTheFile() throws Exception {
        String head = "datasets/shepp-logan-128.fld";
        String javaCommand = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        for (String command : new String[] {"render", "bench"}) {
            java.util.List<String> args = new java.util.ArrayList<>(List.of(javaCommand, "-Xmx20m", "-cp", System.getProperty("java.class.path"),
                    "volvis.app.Main", command, head, "--interpolation", "cubic-bspline", "--mode", "mip", "--size", "16"));
            args.addAll(command.equals("render") ? List.of("--out", tmp.resolve("m.png").toString()) : List.of("--frames", "1"));
            Process p = new ProcessBuilder(args).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
            String err = new String(p.getErrorStream().readAllBytes(), java.nio.charset.StandardCharsets.UTF_8).strip();
            assertTrue(p.waitFor(120, java.util.concurrent.TimeUnit.SECONDS));
            assertEquals(1, p.exitValue(), err);
            assertTrue(err.startsWith("volvis: " + head + ": tricubic filtering needs "), command + ": " + err);
            assertEquals(1, err.lines().count(), err);
        }
    }

    /**
     * A 2D image of a body (a MetaImage in LPS, a sheet across z) is seen face on, from the feet as an axial plane is, in
     * every mode's default view; the body's front view would see it edge on and draw nothing. Without a frame, a sheet
     * across y is faced too (from +y), and one across z keeps DESIGN.md's camera.
     */
    @Test
    void aTwoDimensionalImageIsSeenFaceOn() throws Exception {
        byte[] data = new byte[40 * 30];
        java.util.Arrays.fill(data, (byte) 200);
        for (String[] c : new String[][] {{"AnatomicalOrientation = RAI\n", "40 30", "2"}, {"", "40 1 30", "3"}}) {
            Path raw = Files.write(tmp.resolve("sheet.raw"), data);
            Path mhd = Files.writeString(tmp.resolve("sheet.mhd"), "NDims = " + c[2] + "\nDimSize = " + c[1] + "\n" + c[0]
                    + "ElementType = MET_UCHAR\nElementDataFile = " + raw.getFileName() + "\n");
            for (String mode : new String[] {"mip", "slicer", "average"}) {
                Path png = tmp.resolve("sheet-" + mode + ".png");
                Run r = run("render", mhd.toString(), "--mode", mode, "--size", "32", "--no-legend", "--out", png.toString());
                assertEquals(0, r.code(), r.err());
                BufferedImage img = ImageIO.read(png.toFile());
                int lit = 0;
                for (int y = 0; y < 32; y++) {
                    for (int x = 0; x < 32; x++) {
                        lit += (img.getRGB(x, y) & 0xFF) > 100 ? 1 : 0;
                    }
                }
                assertTrue(lit > 200, c[1] + ", " + mode + ": the sheet is seen, " + lit + " pixels");
            }
        }
        volvis.volume.Volume across = new volvis.volume.Volume("z", volvis.volume.DataType.BYTE, new int[] {4, 3, 1}, new double[] {1, 1, 1},
                new double[3], new float[12]);
        assertSameCamera(volvis.render.Camera.resetFor(across, 0, 0, 1), RenderOptions.camera(across, false, null, null, null, 0, null));
    }

    /** An image too large for the heap is refused before it is rendered, as the image's fault, not the data's. */
    @Test
    void anImageTooLargeForTheHeapIsSaidBeforeItIsRendered() throws Exception {
        String head = "datasets/shepp-logan-128.fld";
        String javaCommand = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        String[][] commands = {
            {"render", head, "--size", "4096", "--out", tmp.resolve("big.png").toString()},
            {"bench", head, "--size", "4096", "--frames", "1"},
            {"figure", head, "--modes", "mip,slicer", "--size", "4096", "--out", tmp.resolve("big.png").toString()},
        };
        for (String[] command : commands) {
            java.util.List<String> args = new java.util.ArrayList<>(List.of(javaCommand, "-Xmx48m", "-cp", System.getProperty("java.class.path"),
                    "volvis.app.Main"));
            args.addAll(List.of(command));
            Process p = new ProcessBuilder(args).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
            String err = new String(p.getErrorStream().readAllBytes(), java.nio.charset.StandardCharsets.UTF_8).strip();
            assertTrue(p.waitFor(120, java.util.concurrent.TimeUnit.SECONDS));
            assertEquals(1, p.exitValue(), err);
            assertTrue(err.matches(command[0].equals("figure")
                    ? "volvis: a \\d+ x \\d+ figure of 1 x 2 cells needs [\\d.]+ MB but the heap has [\\d.]+ MB free \\(raise -Xmx\\)"
                    : "volvis: --size 4096: a 4096 x 4096 image needs 256\\.0 MB but the heap has [\\d.]+ MB free \\(raise -Xmx or make it smaller\\)"),
                    command[0] + ": " + err);
        }
        assertFalse(Files.exists(tmp.resolve("big.png")));
    }

    /**
     * A figure whose heap holds the volume but not its gradient: the MIP cell is drawn (figure makes the gradient only
     * for the cells that need it) and the 2D cell says, in red and once on stderr, that the gradient does not fit,
     * naming the file; exit 0. (figure made every scene's gradient: no cell could be drawn.)
     */
    @Test
    void aFigureMakesTheGradientOnlyForTheCellsThatNeedIt() throws Exception {
        int n = 160;
        byte[] head = ("NRRD0004\ntype: uchar\ndimension: 3\nsizes: " + n + " " + n + " " + n + "\nencoding: raw\n\n")
                .getBytes(java.nio.charset.StandardCharsets.US_ASCII);
        byte[] data = new byte[n * n * n];
        for (int i = 0; i < data.length; i++) {
            data[i] = (byte) ((i * 7) ^ (i >> 9));
        }
        Path big = tmp.resolve("big.nrrd");
        Files.write(big, head);
        Files.write(big, data, java.nio.file.StandardOpenOption.APPEND);
        Path png = tmp.resolve("two.png");
        String javaCommand = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        // 32 MB: the volume's 16 MB as floats fit, its gradient's 23 MB beside it do not
        Process p = new ProcessBuilder(javaCommand, "-Xmx32m", "-cp", System.getProperty("java.class.path"), "volvis.app.Main", "figure",
                big.toString(), "--modes", "mip,tf2d", "--size", "32", "--out", png.toString()).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        String err = new String(p.getErrorStream().readAllBytes(), java.nio.charset.StandardCharsets.UTF_8).strip();
        assertTrue(p.waitFor(120, java.util.concurrent.TimeUnit.SECONDS));
        assertEquals(0, p.exitValue(), err);
        assertTrue(err.startsWith("volvis: " + big + ": the gradient needs "), err);
        assertEquals(1, err.lines().count(), err);
        BufferedImage img = ImageIO.read(png.toFile());
        int lit = 0;
        int red = 0;
        for (int y = img.getHeight() - 32; y < img.getHeight(); y++) {
            for (int x = img.getWidth() - 64; x < img.getWidth(); x++) {
                int rgb = img.getRGB(x, y);
                boolean mip = x < img.getWidth() - 32;
                if (mip) {
                    assertFalse(isErrorRed(rgb), "the MIP cell is drawn, not an error");
                    lit += (rgb & 0xFF) > 30 ? 1 : 0;
                } else {
                    red += isErrorRed(rgb) ? 1 : 0;
                }
            }
        }
        assertTrue(lit > 100, "the MIP cell's pixels: " + lit);
        assertTrue(red > 10, "the 2D cell's error text: " + red);
    }

    /**
     * A body in RAS, rendered by render and by figure: its sagittal plane (x) is faced with superior up, as the window
     * shows it, so the superior half of a volume bright above and dark below is the image's upper half; DESIGN.md's
     * camera would show it from +x with anterior up, the bright half on one side.
     */
    @Test
    void renderAndFigureShowABodyInRasWithSuperiorUp() throws Exception {
        StringBuilder values = new StringBuilder();
        for (int k = 0; k < 8; k++) {
            for (int j = 0; j < 8; j++) {
                for (int i = 0; i < 8; i++) {
                    values.append(k >= 4 ? "200 " : "0 ");
                }
            }
        }
        Path ras = Files.writeString(tmp.resolve("body.nrrd"), "NRRD0004\ntype: uchar\ndimension: 3\nspace: right-anterior-superior\n"
                + "sizes: 8 8 8\nspace directions: (1,0,0) (0,1,0) (0,0,1)\nspace origin: (0,0,0)\nencoding: ascii\n\n" + values);
        Path one = tmp.resolve("sag.png");
        assertEquals(0, run("render", ras.toString(), "--mode", "slicer", "--slice", "x:0.5", "--size", "64", "--out", one.toString()).code());
        Path grid = tmp.resolve("sag-fig.png");
        assertEquals(0, run("figure", ras.toString(), "--modes", "slicer", "--slice", "x:0.5", "--size", "64", "--no-legend", "--out",
                grid.toString()).code());
        for (Path p : List.of(one, grid)) {
            BufferedImage img = ImageIO.read(p.toFile());
            // the last 64 x 64 of the image: the render itself, or the figure's one cell
            int x0 = img.getWidth() - 64;
            int y0 = img.getHeight() - 64;
            long top = 0;
            long bottom = 0;
            long left = 0;
            long right = 0;
            for (int y = 0; y < 64; y++) {
                for (int x = 0; x < 64; x++) {
                    int g = img.getRGB(x0 + x, y0 + y) >> 8 & 0xff;
                    top += y < 32 ? g : 0;
                    bottom += y >= 32 ? g : 0;
                    left += x < 32 ? g : 0;
                    right += x >= 32 ? g : 0;
                }
            }
            assertTrue(top > 4 * bottom + 1000, p.getFileName() + ": superior up: top " + top + ", bottom " + bottom);
            assertTrue(Math.abs(left - right) < (left + right) / 4, p.getFileName() + ": the halves left and right alike: " + left + ", " + right);
        }
    }

    /**
     * One 12³ body in three storages: RAS with its axes as stored, RAS with i stored from right to left, and LPS (i and j
     * the other way round), each placed where the first is. Anterior slab 200, the patient's right slab 120, superior
     * slab 80, the rest 60 (and one 0, so that the grey map's window starts at 0).
     */
    private Path[] oneBodyThreeWays() throws Exception {
        String[][] heads = {
            {"ras.nrrd", "right-anterior-superior", "(1,0,0) (0,1,0) (0,0,1)", "(0,0,0)"},
            {"ras-flipped.nrrd", "right-anterior-superior", "(-1,0,0) (0,1,0) (0,0,1)", "(11,0,0)"},
            {"lps.nrrd", "left-posterior-superior", "(1,0,0) (0,1,0) (0,0,1)", "(-11,-11,0)"},
        };
        Path[] files = new Path[3];
        for (int f = 0; f < 3; f++) {
            StringBuilder values = new StringBuilder();
            for (int k = 0; k < 12; k++) {
                for (int j = 0; j < 12; j++) {
                    for (int i = 0; i < 12; i++) {
                        // the voxel's place in RAS indices: a towards the right, b anterior, c superior
                        int a = f == 0 ? i : 11 - i;
                        int b = f == 2 ? 11 - j : j;
                        int c = k;
                        int v = b >= 9 ? 200 : a >= 9 ? 120 : c >= 9 ? 80 : a == 0 && b == 0 && c == 0 ? 0 : 60;
                        values.append(v).append(' ');
                    }
                }
            }
            files[f] = Files.writeString(tmp.resolve(heads[f][0]), "NRRD0004\ntype: uchar\ndimension: 3\nspace: " + heads[f][1]
                    + "\nsizes: 12 12 12\nspace directions: " + heads[f][2] + "\nspace origin: " + heads[f][3] + "\nencoding: ascii\n\n" + values);
        }
        return files;
    }

    /** The centre of the pixels of grey level {@code level} (within 12) in a 64² image, as fractions of its side: {x, y}. */
    private static double[] centreOf(BufferedImage img, int level) {
        double sx = 0;
        double sy = 0;
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                if (Math.abs((img.getRGB(x, y) >> 8 & 0xff) - level) <= 12) {
                    sx += x + 0.5;
                    sy += y + 0.5;
                    n++;
                }
            }
        }
        assertTrue(n > 20, "pixels of level " + level + ": " + n);
        return new double[] {sx / n / img.getWidth(), sy / n / img.getHeight()};
    }

    /**
     * The slicer faces a body's planes as a radiologist reads them, whichever way the file stores its axes: the sagittal
     * plane with anterior on the left, the coronal with the patient's right on the left, the axial from the feet with
     * anterior up and the right on the left; superior up in the first two. The three storages of one body give one image.
     */
    @Test
    void theSlicerShowsABodysPlanesAsRadiologistsReadThemHoweverTheFileStoresItsAxes() throws Exception {
        Path[] files = oneBodyThreeWays();
        // grey levels of the slabs: 255 v / 200
        int anterior = 255;
        int right = 153;
        int superior = 102;
        for (String plane : new String[] {"x", "y", "z"}) {
            BufferedImage first = null;
            for (Path f : files) {
                Path out = tmp.resolve(plane + "-" + f.getFileName() + ".png");
                assertEquals(0, run("render", f.toString(), "--mode", "slicer", "--slice", plane + ":0.5", "--size", "64", "--no-legend",
                        "--out", out.toString()).code());
                BufferedImage img = ImageIO.read(out.toFile());
                String what = plane + " of " + f.getFileName();
                switch (plane) {
                    case "x" -> {
                        assertTrue(centreOf(img, anterior)[0] < 0.4, what + ": anterior on the left");
                        assertTrue(centreOf(img, superior)[1] < 0.4, what + ": superior up");
                    }
                    case "y" -> {
                        assertTrue(centreOf(img, right)[0] < 0.4, what + ": the patient's right on the left");
                        assertTrue(centreOf(img, superior)[1] < 0.4, what + ": superior up");
                    }
                    default -> {
                        assertTrue(centreOf(img, right)[0] < 0.4, what + ": the patient's right on the left");
                        assertTrue(centreOf(img, anterior)[1] < 0.4, what + ": anterior up");
                    }
                }
                if (first == null) {
                    first = img;
                } else {
                    int differ = 0;
                    for (int y = 0; y < 64; y++) {
                        for (int x = 0; x < 64; x++) {
                            differ += Math.abs((img.getRGB(x, y) >> 8 & 0xff) - (first.getRGB(x, y) >> 8 & 0xff)) > 8 ? 1 : 0;
                        }
                    }
                    assertTrue(differ < 40, what + ": " + differ + " pixels differ from " + files[0].getFileName() + "'s");
                }
            }
        }
    }

    /** The same eye and the same ray through each pixel of a 16 x 12 image, to 1e-12. */
    private static void assertSameCamera(volvis.render.Camera want, volvis.render.Camera got) {
        assertArrayEquals(want.eye(), got.eye(), 1e-12, "eye");
        double[] a = new double[3];
        double[] b = new double[3];
        for (int y = 0; y < 12; y++) {
            for (int x = 0; x < 16; x++) {
                want.rayDirection(x, y, 16, 12, a);
                got.rayDirection(x, y, 16, 12, b);
                assertArrayEquals(a, b, 1e-12, "ray " + x + ", " + y);
            }
        }
    }

    private static boolean isErrorRed(int p) {
        int r = p >> 16 & 0xff;
        int g = p >> 8 & 0xff;
        int b = p & 0xff;
        return r > 120 && r > g + 40 && r > b + 40;
    }

    @Test
    void theSlicersXAndYPlanesAreFacedUnlessAnAngleIsGiven() throws Exception {
        String head = "datasets/shepp-logan-128.fld";
        // y from above with +z up, as the window faces it: azimuth 180 at elevation 90
        String[][] cases = {{"x:0.4", "--azimuth", "90"}, {"y:0.6", "--elevation", "90", "--azimuth", "180"}};
        for (String[] c : cases) {
            Path faced = tmp.resolve("faced.png");
            Run facedRun = run("render", head, "--mode", "slicer", "--slice", c[0], "--size", "48", "--no-legend", "--out", faced.toString());
            assertEquals(0, facedRun.code());
            assertEquals("", facedRun.err(), "faced: no note");
            Path given = tmp.resolve("given.png");
            String[] angles = java.util.Arrays.copyOfRange(c, 1, c.length);
            assertEquals(0, run(Stream.concat(Stream.of("render", head, "--mode", "slicer", "--slice", c[0], "--size", "48", "--no-legend",
                    "--out", given.toString()), Stream.of(angles)).toArray(String[]::new)).code());
            BufferedImage a = ImageIO.read(faced.toFile());
            BufferedImage b = ImageIO.read(given.toFile());
            int lit = 0;
            for (int y = 0; y < 48; y++) {
                for (int x = 0; x < 48; x++) {
                    assertEquals(b.getRGB(x, y), a.getRGB(x, y), c[0] + ": as with " + c[1] + " " + c[2] + " at " + x + "," + y);
                    lit += (a.getRGB(x, y) & 0xFFFFFF) != 0 ? 1 : 0;
                }
            }
            assertTrue(lit > 48 * 48 / 10, c[0] + ": the plane is seen, not edge on: " + lit + " pixels lit");
            // an angle of one's own is kept: edge on, almost nothing
            Path edge = tmp.resolve("edge.png");
            Run edgeRun = run("render", head, "--mode", "slicer", "--slice", c[0], "--azimuth", "0", "--size", "48", "--no-legend", "--out",
                    edge.toString());
            assertEquals(0, edgeRun.code());
            // and said: the user asked for an angle, perhaps not for a line
            assertEquals("volvis: the slicer's " + c[0].substring(0, 1) + " plane is seen edge on from the angle given; leave out --azimuth"
                    + " and --elevation to face it\n", edgeRun.err());
            BufferedImage e = ImageIO.read(edge.toFile());
            int edgeLit = 0;
            for (int y = 0; y < 48; y++) {
                for (int x = 0; x < 48; x++) {
                    edgeLit += (e.getRGB(x, y) & 0xFFFFFF) != 0 ? 1 : 0;
                }
            }
            assertTrue(edgeLit < lit / 4, c[0] + " with --azimuth 0: " + edgeLit + " pixels lit");
        }
        // a grid turned in world (its z along world y, as a coronal acquisition's): its z plane is faced too
        volvis.volume.Grid turned = volvis.volume.Grid.fromAffine(new int[] {4, 4, 4}, new double[] {1, 0, 0, 0, 0, 1, 0, -1, 0},
                new double[] {0, 0, 0});
        volvis.volume.Volume v = new volvis.volume.Volume("t", volvis.volume.DataType.FLOAT, turned, new float[64]);
        assertArrayEquals(new double[] {0, 0, -1}, volvis.render.Slice.Axis.Y.worldDirection(v), 1e-12,
                "the grid's y is world -z: the eye on that side");
        assertArrayEquals(new double[] {0, 1, 0}, volvis.render.Slice.Axis.Z.worldDirection(v), 1e-12,
                "the grid's z is world +y: from above");
        assertEquals(null, volvis.render.Slice.Axis.VIEW.worldDirection(v));
        // a body in RAS or LPS is seen from the front as the window sees it (ViewCameraTest checks the window's half), its
        // planes faced with superior up, and bench turns a faced view about superior
        for (String frame : new String[] {"RAS", "LPS"}) {
            double[] home = volvis.render.Camera.home(frame);
            assertSameCamera(volvis.render.Camera.resetFor(v, 30, 10, 1, home), RenderOptions.camera(v, false, null, 30.0, 10.0, 0, frame));
            assertSameCamera(volvis.render.Camera.resetFor(v, 45, 0, 1, home), RenderOptions.camera(v, false, null, null, null, 45, frame));
            volvis.render.Slice x = new volvis.render.Slice(volvis.render.Slice.Axis.X, 0.5);
            // from the side planeSide gives, the patient's left (theSlicerShowsABodysPlanes... checks the images)
            assertSameCamera(volvis.render.Camera.facing(v, volvis.render.Camera.planeSide(volvis.render.Slice.Axis.X.worldDirection(v), frame),
                    1, home), RenderOptions.camera(v, true, x, null, null, 0, frame));
            double[] up = RenderOptions.camera(v, true, x, null, null, 0, frame).up();
            assertArrayEquals(new double[] {0, 0, 1}, up, 1e-9, frame + ": the sagittal plane with superior up");
        }
        // without a frame, DESIGN.md's camera to the last bit
        assertSameCamera(volvis.render.Camera.resetFor(v, 30, 10, 1), RenderOptions.camera(v, false, null, 30.0, 10.0, 0, null));
        // bench turns a faced view about +y as it turns any other
        assertArrayEquals(new double[] {1, 0, 0}, RenderOptions.turned(new double[] {0, 0, 1}, 90, volvis.render.Camera.home(null)), 1e-12);
        // figure: a bare word that names no preset is a bad argument there too
        Run word = run("figure", head, head, "--tf", "ct-bone,bogus", "--modes", "composite", "--rows", "inputs", "--size", "32", "--out",
                tmp.resolve("f.png").toString());
        assertEquals(2, word.code(), word.err());
        assertTrue(word.err().startsWith("volvis: --tf: no preset or file 'bogus'"), word.err());
        // a figure of no rows (an input whose only field is VTK's mask, which figures leave out) is a bad argument
        Path masks = Files.writeString(tmp.resolve("masks.vti"), "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\""
                + " byte_order=\"LittleEndian\">\n<ImageData WholeExtent=\"0 1 0 1 0 1\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n"
                + "<Piece Extent=\"0 1 0 1 0 1\">\n<PointData>\n<DataArray type=\"UInt8\" Name=\"vtkValidPointMask\" format=\"ascii\">"
                + "1 1 1 1 1 1 1 1</DataArray>\n</PointData>\n</Piece>\n</ImageData>\n</VTKFile>\n");
        Run empty = run("figure", masks.toString(), "--rows", "fields", "--size", "32", "--out", tmp.resolve("e.png").toString());
        assertEquals(2, empty.code(), empty.err());
        assertTrue(empty.err().startsWith("volvis: nothing to draw: no fields to lay out"), empty.err());
        assertFalse(Files.exists(tmp.resolve("e.png")));
        // before any input is opened: a missing input is not what it says
        Run first = run("figure", "no/such.fld", "--tf", "bogus", "--out", tmp.resolve("g.png").toString());
        assertEquals(2, first.code(), first.err());
    }

    @Test
    void benchWarmsUpAsToldAndRefusesNoWarmUp() {
        Run r = run("bench", "datasets/shepp-logan-128.fld", "--frames", "2", "--warmup", "4", "--size", "16", "--threads", "1");
        assertEquals(0, r.code(), r.err());
        // only the timed frames are listed
        assertEquals(2, r.out().lines().filter(l -> l.startsWith("frame ")).count(), r.out());
        Run none = run("bench", "datasets/shepp-logan-128.fld", "--warmup", "0");
        assertEquals(2, none.code());
        assertEquals("volvis: --warmup must lie in 1..1000000: 0", none.err().strip().lines().findFirst().orElse(""));
    }

    @Test
    void figureLaysOutOneRowPerFileAndOneColumnPerMode() throws Exception {
        Path png = tmp.resolve("grid.png");
        Run r = run("figure", "datasets/shepp-logan-128.fld", "datasets/marschner-lobb-41.fld", "--modes", "slicer,mip,composite",
                "--size", "64", "--out", png.toString());
        assertEquals(0, r.code(), r.err());
        BufferedImage img = ImageIO.read(png.toFile());
        int label = 18;
        int rowLabel = img.getWidth() - 3 * 64;
        assertTrue(rowLabel > 40, "room for the file names");
        assertEquals(label + 2 * 64, img.getHeight());
        // the MIP cell of the phantom row shows the bright core at its centre
        assertTrue((img.getRGB(rowLabel + 64 + 32, label + 32) & 0xFF) > 100);
        assertEquals(2, run("figure", "datasets/shepp-logan-128.fld", "--modes", "xray", "--out", png.toString()).code());
        assertEquals(2, run("figure", "datasets/shepp-logan-128.fld", "--rows", "modes", "--cols", "modes", "--out", png.toString()).code());
        assertEquals(2, run("figure", "datasets/shepp-logan-128.fld", "--rows", "colours", "--out", png.toString()).code());
        assertEquals(2, run("figure", "datasets/shepp-logan-128.fld", "datasets/marschner-lobb-41.fld", "--rows", "fields",
                "--cols", "modes", "--out", png.toString()).code(), "two inputs need the inputs axis");
    }

    /** The cells of a grid: {@code rows} x {@code cols} images of {@code size}, below a label row, right of the row labels. */
    private static int[][] cellMeans(BufferedImage img, int rows, int cols, int size) {
        int label = Math.max(18, size / 12);
        int rowLabel = img.getWidth() - cols * size;
        assertEquals(label + rows * size, img.getHeight(), "height: the label row and one row of cells per row");
        int[][] means = new int[rows][cols];
        for (int r = 0; r < rows; r++) {
            for (int c = 0; c < cols; c++) {
                long sum = 0;
                for (int y = 0; y < size; y++) {
                    for (int x = 0; x < size; x++) {
                        int p = img.getRGB(rowLabel + c * size + x, label + r * size + y);
                        sum += (p >> 16 & 0xFF) + (p >> 8 & 0xFF) + (p & 0xFF);
                    }
                }
                means[r][c] = (int) (sum / ((long) size * size));
            }
        }
        return means;
    }

    private static boolean hasText(BufferedImage img, int x0, int y0, int x1, int y1) {
        for (int y = y0; y < y1; y++) {
            for (int x = x0; x < x1; x++) {
                if ((img.getRGB(x, y) & 0xFF) > 200) {
                    return true;
                }
            }
        }
        return false;
    }

    /**
     * What {@code render FILE args --out} writes must be the product renderer's image of {@code scene} from {@code cam}
     * with {@code s}, as the window's Save writes it (the legend drawn by the same class): each option read into the
     * settings, camera or transfer function it names.
     */
    private void assertRenders(String file, String[] args, volvis.render.Scene scene, volvis.render.Camera cam,
            volvis.render.RenderSettings s) throws Exception {
        Path png = tmp.resolve("opt.png");
        String[] all = Stream.concat(Stream.of("render", file, "--out", png.toString(), "--size", "40"), Stream.of(args)).toArray(String[]::new);
        Run r = run(all);
        assertEquals(0, r.code(), r.err());
        BufferedImage got = ImageIO.read(png.toFile());
        BufferedImage want;
        try (volvis.render.RaycastRenderer renderer = new volvis.render.RaycastRenderer()) {
            volvis.render.RenderResult img = renderer.render(scene, cam, 40, 40, s);
            want = volvis.io.ColourLegend.image(img, volvis.io.ColourLegend.of(scene.volume(), scene.transferFunction(), s));
        }
        int differ = 0;
        for (int y = 0; y < 40; y++) {
            for (int x = 0; x < 40; x++) {
                differ += (got.getRGB(x, y) | 0xFF000000) != (want.getRGB(x, y) | 0xFF000000) ? 1 : 0;
            }
        }
        assertEquals(0, differ, String.join(" ", args) + ": pixels that differ from the renderer's image");
    }

    @Test
    void theViewSamplingAndPresetOptionsGiveTheRenderersImageForWhatTheyName() throws Exception {
        String head = "datasets/shepp-logan-128.fld";
        volvis.volume.Volume v = volvis.io.AvsReader.read(Path.of(head), volvis.io.LoadProgress.NONE);
        volvis.tf.TransferFunction dflt = volvis.tf.TransferFunction.defaultFor(v);
        var none2d = new volvis.tf.TransferFunction2D(java.util.List.of());
        var plain = new volvis.render.Scene(v, null, dflt, none2d);
        var front = volvis.render.Camera.resetFor(v, 0, 0, 1);
        var b = volvis.render.RenderSettings.builder();
        // the slice: its axis and its position
        // (an x plane is faced from +x unless an angle is given)
        assertRenders(head, new String[] {"--mode", "slicer", "--slice", "x:0.25", "--no-legend"}, plain, volvis.render.Camera.resetFor(v, 90, 0, 1),
                b.mode(volvis.render.RenderMode.SLICER).slice(new volvis.render.Slice(volvis.render.Slice.Axis.X, 0.25)).build());
        assertRenders(head, new String[] {"--mode", "slicer", "--slice", "z:0.7", "--no-legend"}, plain, front,
                b.mode(volvis.render.RenderMode.SLICER).slice(new volvis.render.Slice(volvis.render.Slice.Axis.Z, 0.7)).build());
        // the camera's azimuth and elevation
        assertRenders(head, new String[] {"--azimuth", "30", "--elevation", "20"}, plain, volvis.render.Camera.resetFor(v, 30, 20, 1),
                volvis.render.RenderSettings.builder().build());
        // shading (with the gradient the command computes) and a step of its own
        var shaded = new volvis.render.Scene(v, volvis.volume.GradientVolume.of(v), dflt, none2d);
        assertRenders(head, new String[] {"--shading", "--step", "0.25"}, shaded, front,
                volvis.render.RenderSettings.builder().shading(true).step(0.25).build());
        // a CT preset by name, placed from the data
        String ct = TestData.dataset("fld/stent-ct.fld").toString();
        volvis.volume.Volume stent = volvis.io.AvsReader.read(Path.of(ct), volvis.io.LoadProgress.NONE);
        var bone = new volvis.render.Scene(stent, null, volvis.tf.CtPresets.create("ct-bone", stent, volvis.tf.CtPresets.TOP_OPACITY), none2d);
        assertRenders(ct, new String[] {"--tf", "ct-bone"}, bone, volvis.render.Camera.resetFor(stent, 0, 0, 1),
                volvis.render.RenderSettings.builder().build());
        // one preset of a file that holds several, by name
        Path many = java.nio.file.Files.writeString(tmp.resolve("many.json"), "[{\"Name\": \"Grey\", \"RGBPoints\": [0,1,1,1, 1,1,1,1]},"
                + " {\"Name\": \"Hot\", \"RGBPoints\": [0,1,0,0, 0.5,1,1,0, 1,1,1,1], \"Points\": [0,0,0.5,0, 0.3,0,0.5,0, 1,0.4,0.5,0]}]");
        var hot = new volvis.render.Scene(v, null, volvis.io.PresetIO.read1D(many, "Hot"), none2d);
        assertRenders(head, new String[] {"--tf", many + "#Hot"}, hot, front, volvis.render.RenderSettings.builder().build());
        Run wrong = run("render", head, "--tf", many + "#Cold", "--size", "8", "--out", tmp.resolve("x.png").toString());
        assertEquals("volvis: " + many + ": no preset named 'Cold' (it holds Grey, Hot)", wrong.err().strip());
        assertTrue(wrong.code() != 0);
    }

    @Test
    void figureTakesTheSliceStepAndThreadsThatRenderTakes() throws Exception {
        String head = "datasets/shepp-logan-128.fld";
        Path fig = tmp.resolve("fig.png");
        Run r = run("figure", head, "--modes", "slicer,composite", "--slice", "x:0.3", "--step", "0.75", "--threads", "1", "--jitter", "0",
                "--size", "40", "--out", fig.toString());
        assertEquals(0, r.code(), r.err());
        BufferedImage img = ImageIO.read(fig.toFile());
        int left = img.getWidth() - 2 * 40;
        int top = Math.max(18, 40 / 12);
        String[][] cells = {{"--mode", "slicer", "--slice", "x:0.3"}, {"--mode", "composite", "--step", "0.75"}};
        for (int c = 0; c < cells.length; c++) {
            Path one = tmp.resolve("one.png");
            String[] args = Stream.concat(Stream.of("render", head, "--size", "40", "--out", one.toString()), Stream.of(cells[c])).toArray(String[]::new);
            assertEquals(0, run(args).code());
            BufferedImage want = ImageIO.read(one.toFile());
            int differ = 0;
            for (int y = 0; y < 40; y++) {
                for (int x = 0; x < 40; x++) {
                    differ += (want.getRGB(x, y) | 0xFF000000) != (img.getRGB(left + c * 40 + x, top + y) | 0xFF000000) ? 1 : 0;
                }
            }
            assertEquals(0, differ, String.join(" ", cells[c]) + ": the cell is render's image");
        }
        assertEquals(2, run("figure", head, "--step", "-1", "--out", fig.toString()).code());
        assertEquals(2, run("figure", head, "--slice", "w:2", "--out", fig.toString()).code());
    }

    @Test
    void theReportsThreeTablesAreOneCommandEach() throws Exception {
        String a = TestData.dataset("series/impact-a.pvd").toString();
        String b = TestData.dataset("series/impact-b.pvd").toString();
        int size = 48;
        Path t1 = tmp.resolve("table1.png");
        Run r = run("figure", a, "--rows", "fields", "--fields", "tev,v02,v03,prs", "--cols", "modes",
                "--modes", "slicer,mip,composite,tf2d,tf2d+shading", "--time", "4", "--size", "" + size, "--jitter", "0", "--out", t1.toString());
        assertEquals(0, r.code(), r.err());
        BufferedImage img1 = ImageIO.read(t1.toFile());
        // each cell is what render draws for its field and mode (a cell that failed would hold its error instead)
        String[] fields = {"tev", "v02", "v03", "prs"};
        String[][] modes = {{"--mode", "slicer"}, {"--mode", "mip"}, {"--mode", "composite"}, {"--mode", "tf2d"}, {"--mode", "tf2d", "--shading"}};
        int left = img1.getWidth() - 5 * size;
        int top = Math.max(18, size / 12);
        for (int f = 0; f < fields.length; f++) {
            for (int m = 0; m < modes.length; m++) {
                Path cell = tmp.resolve("cell.png");
                String[] args = Stream.concat(Stream.of("render", a, "--field", fields[f], "--time", "4", "--size", "" + size, "--out",
                        cell.toString()), Stream.of(modes[m])).toArray(String[]::new);
                assertEquals(0, run(args).code());
                BufferedImage one = ImageIO.read(cell.toFile());
                int differ = 0;
                for (int y = 0; y < size; y++) {
                    for (int x = 0; x < size; x++) {
                        differ += (one.getRGB(x, y) | 0xFF000000) != (img1.getRGB(left + m * size + x, top + f * size + y) | 0xFF000000) ? 1 : 0;
                    }
                }
                assertEquals(0, differ, fields[f] + " " + String.join(" ", modes[m]) + ": the cell is render's image");
            }
        }
        int[][] m1 = cellMeans(img1, 4, 5, size);
        // every field shows something in compositing, and the fields differ from one another
        java.util.Set<Integer> distinct = new java.util.HashSet<>();
        for (int f = 0; f < 4; f++) {
            assertTrue(m1[f][2] > 0, "composite of field " + f + " is not empty");
            distinct.add(m1[f][2]);
        }
        assertEquals(4, distinct.size(), "four different fields, four different images");
        int rowLabel = img1.getWidth() - 5 * size;
        for (int f = 0; f < 4; f++) {
            assertTrue(hasText(img1, 0, 18 + f * size, rowLabel, 18 + (f + 1) * size), "row label " + f);
        }
        for (int c = 0; c < 5; c++) {
            assertTrue(hasText(img1, rowLabel + c * size, 0, rowLabel + (c + 1) * size, 18), "column label " + c);
        }

        Path t2 = tmp.resolve("table2.png");
        r = run("figure", a, "--rows", "fields", "--cols", "times", "--times", "all", "--modes", "composite",
                "--size", "" + size, "--out", t2.toString());
        assertEquals(0, r.code(), r.err());
        int[][] m2 = cellMeans(ImageIO.read(t2.toFile()), 5, 5, size);
        // tev (third of prs, rho, tev, v02, v03) heats up: its image brightens over the run
        assertTrue(m2[2][4] > m2[2][0], "tev at the last step is brighter than at the first: " + m2[2][0] + " -> " + m2[2][4]);

        Path t3 = tmp.resolve("table3.png");
        r = run("figure", a, b, "--rows", "fields", "--cols", "inputs", "--time", "3", "--modes", "composite",
                "--size", "" + size, "--out", t3.toString());
        assertEquals(0, r.code(), r.err());
        int[][] m3 = cellMeans(ImageIO.read(t3.toFile()), 5, 2, size);
        boolean differ = false;
        for (int f = 0; f < 5; f++) {
            differ |= m3[f][0] != m3[f][1];
        }
        assertTrue(differ, "the two runs differ at step 3 (run b bursts in the air)");
    }

    @Test
    void aCellThatCannotBeRenderedSaysWhyAndTheGridGoesOn() throws Exception {
        Path png = tmp.resolve("bad.png");
        Run r = run("figure", TestData.dataset("series/impact-a.pvd").toString(), "--rows", "fields", "--fields", "tev,nosuch",
                "--cols", "times", "--times", "0,9", "--modes", "mip", "--size", "64", "--out", png.toString());
        assertEquals(0, r.code(), r.err());
        BufferedImage img = ImageIO.read(png.toFile());
        int[][] m = cellMeans(img, 2, 2, 64);
        assertTrue(m[0][0] > 0, "tev at step 0 renders");
        int rowLabel = img.getWidth() - 2 * 64;
        // the others hold a message in red
        for (int[] cell : new int[][] {{0, 1}, {1, 0}, {1, 1}}) {
            boolean red = false;
            for (int y = 0; y < 64 && !red; y++) {
                for (int x = 0; x < 64 && !red; x++) {
                    int p = img.getRGB(rowLabel + cell[1] * 64 + x, 18 + cell[0] * 64 + y);
                    red = (p >> 16 & 0xFF) > 180 && (p & 0xFF) < 140;
                }
            }
            assertTrue(red, "cell " + cell[0] + "," + cell[1] + " says why");
        }
    }

}
