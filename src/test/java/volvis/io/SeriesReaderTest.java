package volvis.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.TestData;
import volvis.volume.DataType;
import volvis.volume.Volume;

class SeriesReaderTest {
    @TempDir
    Path tmp;

    @Test
    void sharedCollectionsMatchWhatVtkRead() throws IOException {
        JsonObject expected = TestData.expected();
        for (String key : new String[] {"series/impact-a.pvd", "series/impact-b.pvd"}) {
            JsonObject e = expected.getAsJsonObject(key);
            Dataset d = VolumeIO.open(TestData.dataset(key));
            assertEquals("pvd", d.format());
            assertEquals(e.get("steps").getAsInt(), d.steps(), key);
            double[] times = new double[d.steps()];
            for (int s = 0; s < times.length; s++) {
                times[s] = e.getAsJsonArray("times").get(s).getAsDouble();
            }
            assertArrayEquals(times, d.times(), 0, key);
            for (int a = 0; a < 3; a++) {
                assertEquals(e.getAsJsonArray("dims").get(a).getAsInt(), d.grid().dims()[a]);
                assertEquals(e.getAsJsonArray("spacing").get(a).getAsDouble(), d.grid().spacing()[a], 1e-9);
                assertEquals(e.getAsJsonArray("origin").get(a).getAsDouble(), d.grid().origin()[a], 1e-6);
            }
            for (Map.Entry<String, JsonElement> fe : e.getAsJsonObject("fields").entrySet()) {
                JsonObject f = fe.getValue().getAsJsonObject();
                double min = Double.POSITIVE_INFINITY;
                double max = Double.NEGATIVE_INFINITY;
                for (int s = 0; s < d.steps(); s++) {
                    Volume v = d.read(fe.getKey(), s, LoadProgress.NONE);
                    if (s == 0) {
                        assertEquals(f.getAsJsonArray("first_step").get(0).getAsDouble(), v.min(), 1e-6 * Math.abs(v.min()) + 1e-9, key + " " + fe.getKey());
                        assertEquals(f.getAsJsonArray("first_step").get(1).getAsDouble(), v.max(), 1e-6 * Math.abs(v.max()) + 1e-9, key + " " + fe.getKey());
                    }
                    min = Math.min(min, v.min());
                    max = Math.max(max, v.max());
                }
                assertEquals(f.get("min").getAsDouble(), min, 1e-6 * Math.abs(min) + 1e-9, key + " " + fe.getKey() + " min over steps");
                assertEquals(f.get("max").getAsDouble(), max, 1e-6 * Math.abs(max) + 1e-9, key + " " + fe.getKey() + " max over steps");
            }
        }
    }

    @Test
    void theSharedFolderAndGlobOpenAsTheSameSeriesAsTheCollection() throws IOException {
        Dataset pvd = VolumeIO.open(TestData.dataset("series/impact-a.pvd"));
        Dataset folder = VolumeIO.open(TestData.dataset("series/impact-a"));
        Dataset glob = VolumeIO.open(TestData.dataset("series/impact-a").resolve("pv_insitu_*.vti"));
        assertEquals("series", folder.format());
        assertArrayEquals(pvd.times(), folder.times(), 0);
        assertArrayEquals(pvd.times(), glob.times(), 0);
        assertArrayEquals(pvd.read("v02", 3, LoadProgress.NONE).values(), folder.read("v02", 3, LoadProgress.NONE).values());
    }

    private static Path step(Path dir, String name, int n, double value, int nx) throws IOException {
        double[] v = new double[nx * 4 * 4];
        java.util.Arrays.fill(v, value);
        v[n] = value + 1;
        return new VtiWriter().dims(nx, 4, 4).add("rho", DataType.FLOAT, 1, v).add("tev", DataType.FLOAT, 1, v).write(dir.resolve(name));
    }

    private Path pvd(String name, String... entries) throws IOException {
        StringBuilder b = new StringBuilder("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n");
        for (int i = 0; i < entries.length; i += 2) {
            b.append("    <DataSet timestep=\"").append(entries[i]).append("\" part=\"0\" file=\"").append(entries[i + 1]).append("\"/>\n");
        }
        b.append("  </Collection>\n</VTKFile>\n");
        return Files.writeString(tmp.resolve(name), b.toString());
    }

    @Test
    void openingReadsOneStepAndAskingForStepThreeReadsOnlyStepThree() throws IOException {
        Path dir = Files.createDirectories(tmp.resolve("run"));
        for (int s = 0; s < 5; s++) {
            step(dir, "s" + s + ".vti", s, 10 * s, 4);
        }
        // listed out of order: the collection is sorted by time
        Path p = pvd("run.pvd", "0.5", "run/s1.vti", "0", "run/s0.vti", "1.5", "run/s3.vti", "1", "run/s2.vti", "2", "run/s4.vti");
        // damage every step but 0 and 3: any read of them would fail
        for (int s : new int[] {1, 2, 4}) {
            Files.writeString(dir.resolve("s" + s + ".vti"), "damaged");
        }
        Dataset d = VolumeIO.open(p);
        assertArrayEquals(new double[] {0, 0.5, 1, 1.5, 2}, d.times(), 0);
        Volume v3 = d.read("tev", 3, LoadProgress.NONE);
        assertEquals(31f, v3.max(), "step 3 is s3.vti");
        FileFormatException e = assertThrows(FileFormatException.class, () -> d.read("tev", 1, LoadProgress.NONE));
        assertTrue(e.getMessage().startsWith(p.toString()) && e.getMessage().contains("step 1 (time 0.5, s1.vti)"), e.getMessage());
    }

    @Test
    void aStepOnAnotherGridOrWithoutAFieldIsNamed() throws IOException {
        Path dir = Files.createDirectories(tmp.resolve("bad"));
        step(dir, "a_001.vti", 0, 1, 4);
        step(dir, "a_002.vti", 0, 1, 5);
        new VtiWriter().dims(4, 4, 4).add("rho", DataType.FLOAT, 1, new double[64]).write(dir.resolve("a_010.vti"));
        Dataset d = VolumeIO.open(dir);
        assertArrayEquals(new double[] {1, 2, 10}, d.times(), 0, "numbers sort as numbers");
        String grid = assertThrows(FileFormatException.class, () -> d.read("rho", 1, LoadProgress.NONE)).getMessage();
        assertTrue(grid.contains("step 1 (time 2, a_002.vti): its grid (5 x 4 x 4") && grid.contains("differs from the first step's (4 x 4 x 4"), grid);
        String field = assertThrows(FileFormatException.class, () -> d.read("rho", 2, LoadProgress.NONE)).getMessage();
        assertTrue(field.contains("step 2 (time 10, a_010.vti): lacks the field tev"), field);
    }

    @Test
    void collectionFaultsAreOneLine() throws IOException {
        step(tmp, "x.vti", 0, 1, 4);
        assertTrue(fail(pvd("empty.pvd")).contains("lists no DataSet"));
        assertTrue(fail(pvd("dup.pvd", "1", "x.vti", "1", "x.vti")).contains("two DataSets have timestep 1"));
        assertTrue(fail(pvd("missing.pvd", "1", "nothere.vti")).contains("step 0 (time 1, nothere.vti): no such file"));
        assertTrue(fail(pvd("nan.pvd", "abc", "x.vti")).contains("non-numeric timestep 'abc'"));
        Path poly = Files.writeString(tmp.resolve("p.pvd"), "<VTKFile type=\"PolyData\"></VTKFile>");
        assertTrue(fail(poly).contains("is VTK PolyData, not a Collection"));
        Path none = Files.createDirectories(tmp.resolve("nothing"));
        Files.writeString(none.resolve("notes.txt"), "x");
        assertTrue(fail(none).contains("no numbered volume files"));
        assertTrue(fail(tmp.resolve("nothing/*.vti")).contains("match *.vti"));
    }

    @Test
    void aCollectionTakesPartZeroOfEachStepAPartThatIsBlankOrMissingIncluded() throws IOException {
        for (int s = 0; s < 4; s++) {
            step(tmp, "s" + s + ".vti", s, s, 4);
        }
        // part 1 of step 0 is a further piece (its file is not even there); " 0 ", "" and no part are part 0
        Path p = Files.writeString(tmp.resolve("parts.pvd"), "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\">\n<Collection>\n"
                + "<DataSet timestep=\"0\" part=\"0\" file=\"s0.vti\"/>\n"
                + "<DataSet timestep=\"0\" part=\"1\" file=\"piece.vti\"/>\n"
                + "<DataSet timestep=\"1\" part=\" 0 \" file=\"s1.vti\"/>\n"
                + "<DataSet timestep=\"2\" part=\"\" file=\"s2.vti\"/>\n"
                + "<DataSet timestep=\"3\" file=\"s3.vti\"/>\n</Collection>\n</VTKFile>\n");
        Dataset d = VolumeIO.open(p);
        assertArrayEquals(new double[] {0, 1, 2, 3}, d.times(), 0);
        for (int s = 0; s < 4; s++) {
            assertEquals(s + 1f, d.read("rho", s, LoadProgress.NONE).max(), "step " + s + " is s" + s + ".vti");
        }
    }

    @Test
    void anUncachedSeriesPassesOnItsFirstStepsFieldsAndRefusesAStepItLacks() throws IOException {
        Path dir = Files.createDirectories(tmp.resolve("u"));
        for (int s = 0; s < 3; s++) {
            step(dir, "u" + s + ".vti", s, 10 * s, 4);
        }
        Dataset d = VolumeIO.openUncached(dir);
        assertEquals("series", d.format());
        assertEquals("rho", d.defaultField());
        assertEquals(null, d.anatomicalFrame(), "VTK image data says no frame");
        assertEquals(1f, d.read("rho", 0, LoadProgress.NONE).max(), "the first step");
        assertEquals(21f, d.read("rho", 2, LoadProgress.NONE).max(), "the last step");
        for (int step : new int[] {-1, 3}) {
            FileFormatException e = assertThrows(FileFormatException.class, () -> d.read("rho", step, LoadProgress.NONE));
            assertEquals(dir + ": no time step " + step + " (steps 0 to 2)", e.getMessage());
        }
    }

    @Test
    void aCollectionOfExactly64MbIsParsedAndOneByteMoreIsRefusedUnread() throws IOException {
        // sparse files of zeros: the limit itself is read (and is no XML), a byte past it is refused by its size
        Path atLimit = tmp.resolve("limit.pvd");
        Path past = tmp.resolve("past.pvd");
        try (java.io.RandomAccessFile f = new java.io.RandomAccessFile(atLimit.toFile(), "rw")) {
            f.setLength(64L << 20);
        }
        try (java.io.RandomAccessFile f = new java.io.RandomAccessFile(past.toFile(), "rw")) {
            f.setLength((64L << 20) + 1);
        }
        String read = assertThrows(FileFormatException.class, () -> SeriesReader.openPvd(atLimit)).getMessage();
        assertTrue(read.contains("not well-formed XML"), read);
        assertEquals(past + ": is larger than 64 MB: not a ParaView collection",
                assertThrows(FileFormatException.class, () -> SeriesReader.openPvd(past)).getMessage());
    }

    @Test
    void aFolderWithoutNumberedFilesNamesTheExtensionsLookedFor() throws IOException {
        Path none = Files.createDirectories(tmp.resolve("none"));
        Files.writeString(none.resolve("notes.txt"), "x");
        String m = fail(none);
        for (String x : VolumeIO.EXTENSIONS) {
            assertTrue(m.contains("." + x), x + " in " + m);
        }
    }

    @Test
    void timesAreWrittenAsIntegersBelow1e15AndAsDoublesFromThere() throws IOException {
        step(tmp, "x.vti", 0, 1, 4);
        assertTrue(fail(pvd("big.pvd", "999999999999999", "x.vti", "999999999999999", "x.vti")).contains("timestep 999999999999999 (x.vti"));
        assertTrue(fail(pvd("huge.pvd", "1e15", "x.vti", "1e15", "x.vti")).contains("timestep 1.0E15 (x.vti"));
    }

    private static String fail(Path p) {
        FileFormatException e = assertThrows(FileFormatException.class, () -> VolumeIO.open(p).readDefault(LoadProgress.NONE));
        assertTrue(e.getMessage().startsWith(p.toString()) && !e.getMessage().contains("\n"), e.getMessage());
        return e.getMessage();
    }

    @Test
    void theCacheKeepsRecentStepsAndDropsTheOldest() throws IOException {
        Path dir = Files.createDirectories(tmp.resolve("c"));
        for (int s = 0; s < 4; s++) {
            step(dir, "c" + s + ".vti", s, s, 4);
        }
        // room for two 4 x 4 x 4 float volumes (256 bytes each)
        CachedDataset d = new CachedDataset(VolumeIO.openUncached(dir), 600);
        Volume first = d.read("rho", 0, LoadProgress.NONE);
        assertEquals(first, d.read("rho", 0, LoadProgress.NONE), "held");
        d.read("rho", 1, LoadProgress.NONE);
        d.read("rho", 2, LoadProgress.NONE);
        assertTrue(d.isCached("rho", 2) && d.isCached("rho", 1));
        assertTrue(!d.isCached("rho", 0), "the least recently used went first");
        String bad = assertThrows(FileFormatException.class, () -> d.read("nope", 0, LoadProgress.NONE)).getMessage();
        assertTrue(bad.contains("no field 'nope' (fields: rho, tev)"), bad);
        assertTrue(assertThrows(FileFormatException.class, () -> d.read("rho", 4, LoadProgress.NONE)).getMessage()
                .contains("no time step 4 (steps 0 to 3)"));
    }

    @Test
    void aGlobIsANameWithAGlobCharacterAnywhereInIt() {
        for (String g : new String[] {"*.vti", "step?.vti", "a[0-9].vti", "{a,b}.vti", "run*", "x*y"}) {
            org.junit.jupiter.api.Assertions.assertTrue(SeriesReader.isGlob(java.nio.file.Path.of("dir", g)), g);
        }
        // the first character counts as much as any other
        org.junit.jupiter.api.Assertions.assertTrue(SeriesReader.isGlob(java.nio.file.Path.of("?")));
        org.junit.jupiter.api.Assertions.assertTrue(SeriesReader.isGlob(java.nio.file.Path.of("[")));
        org.junit.jupiter.api.Assertions.assertTrue(SeriesReader.isGlob(java.nio.file.Path.of("{")));
        for (String n : new String[] {"plain.vti", "step-0001.vti", "a(1).vti"}) {
            org.junit.jupiter.api.Assertions.assertFalse(SeriesReader.isGlob(java.nio.file.Path.of("dir*", n)), "only the name is looked at: " + n);
        }
        org.junit.jupiter.api.Assertions.assertFalse(SeriesReader.isGlob(java.nio.file.Path.of("/")), "a root has no name");
    }

    @Test
    void aPvdIsKnownByItsRootAndCollectionType() {
        java.nio.charset.Charset l1 = java.nio.charset.StandardCharsets.ISO_8859_1;
        org.junit.jupiter.api.Assertions.assertTrue(SeriesReader.looksLikePvd("<?xml?><VTKFile type=\"Collection\">".getBytes(l1)));
        org.junit.jupiter.api.Assertions.assertFalse(SeriesReader.looksLikePvd("<VTKFile type=\"ImageData\">".getBytes(l1)));
        org.junit.jupiter.api.Assertions.assertFalse(SeriesReader.looksLikePvd("<Other type=\"Collection\">".getBytes(l1)));
    }
}
