package volvis.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.TestData;
import volvis.tf.TransferFunction;
import volvis.tf.TriangleWidget;

class PresetIOTest {
    @TempDir
    Path tmp;

    @Test
    void readsTheSharedParaViewPreset() throws IOException {
        Path p = TestData.bench("tf-mni-brain.json");
        org.junit.jupiter.api.Assumptions.assumeTrue(p != null, "the shared bench folder is not here");
        TransferFunction tf = PresetIO.read1D(p);
        // RGBPoints at 0, 40, 90, 255 and Points at 0, 35, 60, 120, 255: the union has seven values
        assertEquals(7, tf.size());
        assertEquals(0.08, tf.evaluate(60).a(), 1e-12);
        assertEquals(0.55, tf.evaluate(40).r(), 1e-12);
        assertEquals(0.08 + (0.35 - 0.08) * 30 / 60.0, tf.evaluate(90).a(), 1e-12);
        assertEquals(0.9, tf.evaluate(255).a(), 1e-12);
        assertEquals((0.55 + 0.95) / 2, tf.evaluate(65).r(), 1e-12);
    }

    @Test
    void writesWhatItReads() throws IOException {
        TransferFunction tf = TransferFunction.greyRamp(-5, 300);
        Path f = tmp.resolve("t.json");
        PresetIO.write1D(tf, "ramp", f);
        TransferFunction back = PresetIO.read1D(f);
        assertEquals(tf.points(), back.points());
        List<TriangleWidget> ws = List.of(new TriangleWidget(10, 0.5, 0.7, 1, 0.5, 0), new TriangleWidget(-3, 2, 0.1, 0, 0, 1));
        Path g = tmp.resolve("w.json");
        PresetIO.write2D(ws, g);
        assertEquals(ws, PresetIO.read2D(g));
    }

    @Test
    void twoPointsAtOneValueAreAStepThatASaveKeeps() throws IOException {
        // ParaView's layout with a step at 100: black and transparent below, white and 0.8 opaque above (found by review)
        Path f = Files.writeString(tmp.resolve("step.json"), "[{\"RGBPoints\": [0,0,0,0, 100,0,0,0, 100,1,1,1, 200,1,1,1],"
                + " \"Points\": [0,0,0.5,0, 100,0,0.5,0, 100,0.8,0.5,0, 200,0.8,0.5,0]}]");
        TransferFunction tf = PresetIO.read1D(f);
        assertEquals(4, tf.size(), "both points at 100");
        assertEquals(0.8, tf.evaluate(150).a(), 1e-12, "above the step");
        assertEquals(0.0, tf.evaluate(50).a(), 1e-12, "below it");
        assertEquals(1.0, tf.evaluate(150).r(), 1e-12);
        // and what the editor makes (a point clamped onto its neighbour) loads back the same
        Path g = tmp.resolve("again.json");
        PresetIO.write1D(tf, "step", g);
        assertEquals(tf.points(), PresetIO.read1D(g).points());
        // a colour step with one opacity point there: both colours, the one opacity
        Path h = Files.writeString(tmp.resolve("colours.json"), "[{\"RGBPoints\": [0,1,0,0, 10,1,0,0, 10,0,0,1, 20,0,0,1],"
                + " \"Points\": [0,0.5,0.5,0, 20,0.5,0.5,0]}]");
        TransferFunction c = PresetIO.read1D(h);
        assertEquals(1.0, c.evaluate(5).r(), 1e-12);
        assertEquals(1.0, c.evaluate(15).b(), 1e-12);
        assertEquals(0.5, c.evaluate(10).a(), 1e-12);
    }

    @Test
    void aPresetWithoutOpacitiesRampsFromTransparentToOpaqueAsParaViewsDefault() throws IOException {
        Path f = Files.writeString(tmp.resolve("colours-only.json"), "[{\"RGBPoints\": [0,0,0,1, 50,0,1,0, 200,1,0,0]}]");
        TransferFunction tf = PresetIO.read1D(f);
        assertEquals(0.0, tf.evaluate(0).a(), 1e-12);
        assertEquals(0.25, tf.evaluate(50).a(), 1e-12);
        assertEquals(1.0, tf.evaluate(200).a(), 1e-12);
        assertEquals(1.0, tf.evaluate(50).g(), 1e-12, "the colours as given");
    }

    @Test
    void aFileOfSeveralPresetsListsThemAndReadsTheOneNamed() throws IOException {
        // as ParaView exports several presets: a list of objects; the second has no name
        Path f = Files.writeString(tmp.resolve("many.json"), "[{\"Name\": \"Red\", \"RGBPoints\": [0,1,0,0, 10,1,0,0]},"
                + " {\"RGBPoints\": [0,0,1,0, 10,0,1,0]}, {\"Name\": \"Blue # dark\", \"RGBPoints\": [0,0,0,1, 10,0,0,0.5],"
                + " \"Points\": [0,0.25,0.5,0, 10,0.5,0.5,0]}]");
        assertEquals(List.of("Red", "preset 2", "Blue # dark"), PresetIO.names(f));
        assertEquals("Red", PresetIO.read1D(f).name(), "without a name, the first");
        TransferFunction blue = PresetIO.read1D(f, "Blue # dark");
        assertEquals("Blue # dark", blue.name());
        assertEquals(0.75, blue.evaluate(5).b(), 1e-12);
        assertEquals(0.375, blue.evaluate(5).a(), 1e-12);
        assertEquals(1.0, PresetIO.read1D(f, "preset 2").evaluate(5).g(), 1e-12);
        // FILE#NAME picks one where no file has the whole name, as --tf takes it
        assertEquals(blue.points(), PresetIO.read1D(Path.of(f + "#Blue # dark")).points());
        assertEquals(blue.points(), PresetIO.read1D(f + "#Blue # dark").points());
        FileFormatException none = assertThrows(FileFormatException.class, () -> PresetIO.read1D(f, "Green"));
        assertEquals(f + ": no preset named 'Green' (it holds Red, preset 2, Blue # dark)", none.getMessage());
        // a name given twice or more is told apart; categorical presets (IndexedColors, no RGBPoints) are not listed
        Path twins = Files.writeString(tmp.resolve("twins.json"), "[{\"Name\": \"Mine\", \"RGBPoints\": [0,1,0,0, 1,1,0,0]},"
                + " {\"Name\": \"Cats\", \"IndexedColors\": [1,0,0, 0,1,0]}, {\"Name\": \"Mine\", \"RGBPoints\": [0,0,0,1, 1,0,0,1]},"
                + " {\"Name\": \"Mine\", \"RGBPoints\": [0,0,1,0, 1,0,1,0]}]");
        assertEquals(List.of("Mine", "Mine (2)", "Mine (3)"), PresetIO.names(twins));
        assertEquals(1.0, PresetIO.read1D(twins, "Mine (2)").evaluate(0.5).b(), 1e-12, "the second Mine");
        assertEquals(1.0, PresetIO.read1D(Path.of(twins + "#Mine (2)")).evaluate(0.5).b(), 1e-12);
        Path cats = Files.writeString(tmp.resolve("cats.json"), "[{\"Name\": \"A\", \"IndexedColors\": [1,0,0]},"
                + " {\"Name\": \"B\", \"IndexedColors\": [0,1,0]}]");
        assertEquals(cats + ": none of its 2 presets has RGBPoints (categorical presets are not read)",
                assertThrows(FileFormatException.class, () -> PresetIO.names(cats)).getMessage());
        // a path with a # of its own: the first split that names a file is taken
        Path hashed = Files.copy(f, tmp.resolve("my#presets.json"));
        assertEquals(blue.points(), PresetIO.read1D(Path.of(hashed + "#Blue # dark")).points());
        // a long list is cut short in the message
        StringBuilder ten = new StringBuilder("[");
        for (int i = 0; i < 10; i++) {
            ten.append(i > 0 ? ", " : "").append("{\"Name\": \"P").append(i).append("\", \"RGBPoints\": [0,1,0,0, 1,1,0,0]}");
        }
        Path many = Files.writeString(tmp.resolve("ten.json"), ten.append("]").toString());
        assertEquals(many + ": no preset named 'X' (it holds P0, P1, P2, P3, P4, P5, P6, P7 and 2 more)",
                assertThrows(FileFormatException.class, () -> PresetIO.read1D(many, "X")).getMessage());
        // one categorical preset alone says what it lacks
        Path cat = Files.writeString(tmp.resolve("cat.json"), "[{\"Name\": \"A\", \"IndexedColors\": [1,0,0]}]");
        assertEquals(cat + ": preset has no RGBPoints list", assertThrows(FileFormatException.class, () -> PresetIO.read1D(cat)).getMessage());
        // one preset without a name is still called by the file
        Path one = Files.writeString(tmp.resolve("lonely.json"), "[{\"RGBPoints\": [0,1,0,0, 10,1,0,0]}]");
        assertEquals(List.of("lonely"), PresetIO.names(one));
    }

    @Test
    void theColourSpaceIsReadBlendedInAndWritten() throws IOException {
        // ParaView's Cool to Warm ends with an opacity point between them: the colour there is the Diverging blend
        Path f = Files.writeString(tmp.resolve("cw.json"), "[{\"Name\": \"Cool to Warm\", \"ColorSpace\": \"Diverging\","
                + " \"RGBPoints\": [0, 0.231373, 0.298039, 0.752941, 1, 0.705882, 0.0156863, 0.14902],"
                + " \"Points\": [0, 0, 0.5, 0, 0.25, 0.1, 0.5, 0, 1, 1, 0.5, 0]}]");
        TransferFunction tf = PresetIO.read1D(f);
        assertEquals(volvis.tf.ColourSpace.DIVERGING, tf.colourSpace());
        assertEquals(List.of(0.0, 0.25, 0.5, 1.0), tf.points().stream().map(volvis.tf.ControlPoint::value).toList(),
                "the ends, the opacity point, and the white middle its segment passes through");
        volvis.tf.TFColor cool = tf.point(0).color();
        volvis.tf.TFColor warm = tf.point(3).color();
        volvis.tf.TFColor quarter = volvis.tf.ColourSpace.DIVERGING.blend(cool, warm, 0.25);
        assertEquals(quarter.withAlpha(0.1), tf.point(1).color(), "the inserted point's colour is the Diverging blend");
        // the middle is ParaView's 0.865 grey, at its opacity
        assertEquals(0.865003, tf.point(2).color().g(), 2e-3);
        assertEquals(0.1 + 0.25 / 0.75 * 0.9, tf.point(2).color().a(), 1e-12);
        // the function against the preset's own blend: the same but where the opacity point splits a half
        double worst = 0;
        double worstOutside = 0;
        for (int i = 0; i <= 100; i++) {
            double x = i / 100.0;
            volvis.tf.TFColor want = volvis.tf.ColourSpace.DIVERGING.blend(cool, warm, x);
            volvis.tf.TFColor got = tf.evaluate(x);
            double d = Math.max(Math.abs(want.r() - got.r()), Math.max(Math.abs(want.g() - got.g()), Math.abs(want.b() - got.b())));
            if (x > 0.25 && x < 0.5) {
                worst = Math.max(worst, d);
            } else {
                worstOutside = Math.max(worstOutside, d);
            }
        }
        assertEquals(0, worstOutside, 1e-9, "exact outside the split half");
        assertTrue(worst < 0.0055, "within 0.0055 (0.0051 when written; the README says so) in the split half: " + worst);
        // written with its space, read back the same
        Path g = tmp.resolve("again.json");
        PresetIO.write1D(tf, "Cool to Warm", g);
        assertTrue(Files.readString(g).contains("\"ColorSpace\": \"Diverging\""));
        TransferFunction back = PresetIO.read1D(g);
        assertEquals(tf.points(), back.points());
        assertEquals(volvis.tf.ColourSpace.DIVERGING, back.colourSpace());
        // three colours, the middle one grey (unsaturated): no segment passes through white, so no middle is kept for an
        // opacity point in either; one beyond the last colour takes the last colour
        Path three = Files.writeString(tmp.resolve("three.json"), "[{\"ColorSpace\": \"Diverging\","
                + " \"RGBPoints\": [0, 0.231373, 0.298039, 0.752941, 1, 0.865, 0.865, 0.865, 2, 0.705882, 0.0156863, 0.14902],"
                + " \"Points\": [0, 0, 0.5, 0, 0.4, 0.1, 0.5, 0, 1.6, 0.2, 0.5, 0, 3, 1, 0.5, 0]}]");
        TransferFunction t3 = PresetIO.read1D(three);
        assertEquals(List.of(0.0, 0.4, 1.0, 1.6, 2.0, 3.0), t3.points().stream().map(volvis.tf.ControlPoint::value).toList());
        volvis.tf.TFColor grey = t3.point(2).color();
        volvis.tf.TFColor w = t3.point(4).color();
        volvis.tf.TFColor want = volvis.tf.ColourSpace.DIVERGING.blend(grey, w, 0.6);
        volvis.tf.TFColor got = t3.point(3).color();
        org.junit.jupiter.api.Assertions.assertArrayEquals(new double[] {want.r(), want.g(), want.b(), 0.2},
                new double[] {got.r(), got.g(), got.b(), got.a()}, 1e-12, "blended in its own segment");
        assertEquals(w.withAlpha(1.0), t3.point(5).color(), "beyond the last colour, the last colour");
        // the same preset without opacity points inside a segment keeps no middle either
        Path plain = Files.writeString(tmp.resolve("plain.json"), "[{\"ColorSpace\": \"Diverging\","
                + " \"RGBPoints\": [0, 0.231373, 0.298039, 0.752941, 1, 0.705882, 0.0156863, 0.14902], \"Points\": [0, 0, 0.5, 0, 1, 1, 0.5, 0]}]");
        assertEquals(2, PresetIO.read1D(plain).size(), "no opacity point splits it: no middle");
        // a name ParaView does not write, or none, blends in RGB
        Path odd = Files.writeString(tmp.resolve("odd.json"), "[{\"ColorSpace\": \"CMYK\", \"RGBPoints\": [0,1,0,0, 1,0,0,1]}]");
        assertEquals(volvis.tf.ColourSpace.RGB, PresetIO.read1D(odd).colourSpace());
        assertEquals(0.5, PresetIO.read1D(odd).evaluate(0.5).r(), 1e-12);
    }

    @Test
    void badPresetsGiveOneLineNamingTheFile() throws IOException {
        Path notJson = Files.writeString(tmp.resolve("a.json"), "[{ RGBPoints: [0, 1, ");
        assertEquals(notJson + ": not valid JSON", assertThrows(FileFormatException.class, () -> PresetIO.read1D(notJson))
                .getMessage().substring(0, notJson.toString().length() + 16));
        Path odd = Files.writeString(tmp.resolve("b.json"), "[{\"RGBPoints\": [0, 1, 1]}]");
        assertEquals(odd + ": RGBPoints must hold a non-empty multiple of 4 numbers, has 3",
                assertThrows(FileFormatException.class, () -> PresetIO.read1D(odd)).getMessage());
        Path range = Files.writeString(tmp.resolve("c.json"), "[{\"RGBPoints\": [0, 1, 1, 2], \"Points\": [0, 0.5, 0.5, 0]}]");
        assertEquals(range + ": RGBPoints: the colour at value 0.0 has a component 2.0 outside [0, 1]",
                assertThrows(FileFormatException.class, () -> PresetIO.read1D(range)).getMessage());
        // an opacity out of range is said to be an opacity, in the list that holds it
        Path opacity = Files.writeString(tmp.resolve("c2.json"), "[{\"RGBPoints\": [0, 0, 0, 0, 9, 1, 1, 1], \"Points\": [0, 0, 0.5, 0, 9, 5, 0.5, 0]}]");
        assertEquals(opacity + ": Points: the opacity at value 9.0 is 5.0, outside [0, 1]",
                assertThrows(FileFormatException.class, () -> PresetIO.read1D(opacity)).getMessage());
        // a folder is said to be one, not to be bad JSON
        Path folder = Files.createDirectory(tmp.resolve("presets.json"));
        assertEquals(folder + ": is a folder, not a file", assertThrows(FileFormatException.class, () -> PresetIO.read1D(folder)).getMessage());
        // a later version of the 2D layout is refused, not half read
        Path v2 = Files.writeString(tmp.resolve("v2.json"), "{\"format\": \"volvis-tf2d\", \"version\": 2, \"widgets\": []}");
        assertEquals(v2 + ": version 2 of the 2D layout is not supported (this VolVis reads version 1)",
                assertThrows(FileFormatException.class, () -> PresetIO.read2D(v2)).getMessage());
        Path w = Files.writeString(tmp.resolve("d.json"), "{\"format\": \"volvis-tf2d\", \"widgets\": [{\"baseIntensity\": 1}]}");
        assertEquals(w + ": widget 0: 'radius' must be a number",
                assertThrows(FileFormatException.class, () -> PresetIO.read2D(w)).getMessage());
        Path zero = Files.writeString(tmp.resolve("e.json"), "{\"format\": \"volvis-tf2d\", \"widgets\": [{\"baseIntensity\": 1,"
                + " \"radius\": 2, \"opacity\": 0.5, \"color\": [1, 1, 1]}, {\"baseIntensity\": 1, \"radius\": 0, \"opacity\": 0.5,"
                + " \"color\": [1, 1, 1]}]}");
        assertEquals(zero + ": widget 1: radius must be positive (intensity units per unit of gradient magnitude): 0.0",
                assertThrows(FileFormatException.class, () -> PresetIO.read2D(zero)).getMessage());
        Path missing = tmp.resolve("none.json");
        assertEquals(missing + ": no such file", assertThrows(FileFormatException.class, () -> PresetIO.read1D(missing)).getMessage());
    }

    @Test
    void mangledPresetsGiveOneLineErrorsNeverACrash() throws IOException {
        String good1 = "[{\"Name\": \"x\", \"RGBPoints\": [0, 0, 0, 0, 40, 0.5, 0.2, 0.1, 255, 1, 1, 1],"
                + " \"Points\": [0, 0, 0.5, 0, 60, 0.1, 0.5, 0, 255, 0.9, 0.5, 0]}]";
        String good2 = "{\"format\": \"volvis-tf2d\", \"version\": 1, \"widgets\": [{\"baseIntensity\": 100,"
                + " \"radius\": 2, \"opacity\": 0.5, \"color\": [1, 0.5, 0]}]}";
        java.util.Random rnd = new java.util.Random(7);
        String alphabet = "0123456789-.,:[]{}\"e aZ";
        for (int trial = 0; trial < 2000; trial++) {
            boolean twoD = trial % 2 == 1;
            char[] c = (twoD ? good2 : good1).toCharArray();
            for (int e = 0; e < 1 + rnd.nextInt(3); e++) {
                c[rnd.nextInt(c.length)] = alphabet.charAt(rnd.nextInt(alphabet.length()));
            }
            Path f = Files.writeString(tmp.resolve("p" + trial + ".json"), new String(c));
            try {
                if (twoD) {
                    PresetIO.read2D(f);
                } else {
                    PresetIO.read1D(f);
                }
            } catch (FileFormatException e) {
                assertEquals(-1, e.getMessage().indexOf('\n'), e.getMessage());
                org.junit.jupiter.api.Assertions.assertTrue(e.getMessage().startsWith(f + ": "), e.getMessage());
            }
        }
    }

    @Test
    void colourAndOpacityListsAtDifferentValuesAreInterpolatedAtEachOthersPoints() throws IOException {
        Path f = tmp.resolve("mixed.json");
        // colour from black at 0 to white at 100; opacity 0 at 0, 0.5 at 25, 1 at 200 (beyond the colours' last point)
        Files.writeString(f, "[{\"Name\": \"mixed\", \"RGBPoints\": [0, 0, 0, 0, 100, 1, 0.5, 0.2],"
                + " \"Points\": [0, 0, 0.5, 0, 25, 0.5, 0.5, 0, 200, 1, 0.5, 0]}]");
        TransferFunction tf = PresetIO.read1D(f);
        List<volvis.tf.ControlPoint> p = tf.points();
        assertEquals(4, p.size(), "the union of both lists' values: 0, 25, 100, 200");
        double[][] expected = {
            // value, r, g, b, a
            {0, 0, 0, 0, 0},
            {25, 0.25, 0.125, 0.05, 0.5},
            {100, 1, 0.5, 0.2, 0.5 + 75.0 / 175 * 0.5},
            {200, 1, 0.5, 0.2, 1},
        };
        for (int i = 0; i < expected.length; i++) {
            volvis.tf.ControlPoint c = p.get(i);
            assertEquals(expected[i][0], c.value(), 1e-12, "value " + i);
            assertEquals(expected[i][1], c.color().r(), 1e-12, "red at " + c.value());
            assertEquals(expected[i][2], c.color().g(), 1e-12, "green at " + c.value());
            assertEquals(expected[i][3], c.color().b(), 1e-12, "blue at " + c.value());
            assertEquals(expected[i][4], c.color().a(), 1e-12, "opacity at " + c.value());
        }
        // a colour point below the first opacity point takes the first opacity; two points at one value: the later one's
        Path g = tmp.resolve("step.json");
        Files.writeString(g, "[{\"RGBPoints\": [-10, 1, 0, 0, 50, 0, 1, 0, 50, 0, 0, 1, 60, 0, 0, 1], \"Points\": [0, 0.2, 0.5, 0, 60, 0.2, 0.5, 0]}]");
        TransferFunction t = PresetIO.read1D(g);
        assertEquals(-10, t.point(0).value(), 0);
        assertEquals(0.2, t.point(0).color().a(), 1e-12, "below the first opacity point");
        volvis.tf.ControlPoint at50 = t.points().stream().filter(c -> c.value() == 50).findFirst().orElseThrow();
        assertEquals(0, at50.color().r(), 1e-12);
        assertEquals(1, at50.color().g(), 1e-12, "the first of two colour points at 50 is reached first from below");
        assertEquals("step", t.name(), "named after the file without a Name");
    }

    @Test
    void aColourBeyondTheLastOfThreeColourPointsIsTheLast() throws IOException {
        Path f = tmp.resolve("three.json");
        Files.writeString(f, "[{\"RGBPoints\": [0, 0, 0, 0, 10, 0.5, 0.5, 0.5, 20, 1, 0.8, 0.6], \"Points\": [0, 0, 0.5, 0, 40, 1, 0.5, 0]}]");
        TransferFunction tf = PresetIO.read1D(f);
        volvis.tf.ControlPoint last = tf.point(tf.size() - 1);
        assertEquals(40, last.value(), 0);
        assertEquals(1, last.color().r(), 1e-12);
        assertEquals(0.8, last.color().g(), 1e-12);
        assertEquals(0.6, last.color().b(), 1e-12);
    }

    @Test
    void aBlankNameIsTheFilesName() throws IOException {
        Path f = tmp.resolve("Blank.JSON");
        Files.writeString(f, "[{\"Name\": \"  \", \"RGBPoints\": [0, 0, 0, 0, 1, 1, 1, 1]}]");
        assertEquals("Blank", PresetIO.read1D(f).name());
    }

    @Test
    void theBundledPresetsReadByName() throws IOException {
        List<String> names = PresetIO.bundledNames();
        assertEquals(List.of("asteroid-prs", "asteroid-tev", "asteroid-v02", "asteroid-v03", "ct-stent"),
                names.stream().sorted().toList());
        for (String n : names) {
            TransferFunction byName = PresetIO.read1D(n);
            assertTrue(byName.size() > 1, n);
            assertEquals(byName.points(), PresetIO.read1D(Path.of(n)).points(), n + " as a path that is no file");
        }
        // a name that is neither a file nor bundled is a missing file
        java.io.IOException e = assertThrows(java.io.IOException.class, () -> PresetIO.read1D("no-such-preset"));
        assertTrue(e.getMessage().contains("no-such-preset"), e.getMessage());
    }

    @Test
    void invalidJsonIsPlacedByLineAndColumn() throws IOException {
        // an unterminated string on the second line: the parser stops at its sixth column
        Path f = Files.writeString(tmp.resolve("cut.json"), "[1,\n  \"x]");
        assertEquals(f + ": not valid JSON (line 2, column 6)", assertThrows(FileFormatException.class, () -> PresetIO.read1D(f)).getMessage());
    }

    @Test
    void aPresetFileIsReadByItsPathGivenAsText() throws IOException {
        Path f = tmp.resolve("mine.json");
        PresetIO.write1D(TransferFunction.greyRamp(0, 10), "mine", f);
        assertEquals(PresetIO.read1D(f).points(), PresetIO.read1D(f.toString()).points());
    }

    @Test
    void writtenPresetsCarryWhatParaViewReads() throws IOException {
        Path f = tmp.resolve("pv.json");
        PresetIO.write1D(TransferFunction.greyRamp(0, 1), "grey", f);
        com.google.gson.JsonObject o = com.google.gson.JsonParser.parseString(Files.readString(f)).getAsJsonArray().get(0).getAsJsonObject();
        assertEquals("grey", o.get("Name").getAsString());
        assertEquals("RGB", o.get("ColorSpace").getAsString());
        Path g = tmp.resolve("w2.json");
        PresetIO.write2D(List.of(new TriangleWidget(10, 0.5, 0.7, 1, 0.5, 0)), g);
        assertEquals(1, com.google.gson.JsonParser.parseString(Files.readString(g)).getAsJsonObject().get("version").getAsInt());
    }

    @Test
    void aSinglePresetObjectReadsAsAListOfOneAndAnEmptyListIsRefused() throws IOException {
        Path one = tmp.resolve("one.json");
        Files.writeString(one, "{\"Name\": \"solo\", \"RGBPoints\": [0, 0, 0, 0, 10, 1, 1, 1]}");
        Path list = tmp.resolve("list.json");
        Files.writeString(list, "[{\"Name\": \"solo\", \"RGBPoints\": [0, 0, 0, 0, 10, 1, 1, 1]}]");
        assertEquals(PresetIO.read1D(list).points(), PresetIO.read1D(one).points());
        assertEquals("solo", PresetIO.read1D(one).name());
        Path empty = tmp.resolve("empty.json");
        Files.writeString(empty, "[]");
        FileFormatException e = assertThrows(FileFormatException.class, () -> PresetIO.read1D(empty));
        assertTrue(e.getMessage().startsWith(empty.toString()) && !e.getMessage().contains("\n"), e.getMessage());
    }
}
