package volvis.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonArray;
import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.TestData;
import volvis.volume.DataType;
import volvis.volume.Grid;
import volvis.volume.Volume;

class VtiReaderTest {
    @TempDir
    Path tmp;

    /** Checks a dataset against an entry of expected.json (read by VTK), field by field. */
    static void assertMatchesExpected(String key, Dataset d, JsonObject e, boolean statistics) throws IOException {
        JsonArray dims = e.getAsJsonArray("dims");
        assertArrayEquals(new int[] {dims.get(0).getAsInt(), dims.get(1).getAsInt(), dims.get(2).getAsInt()}, d.grid().dims(), key);
        for (int a = 0; a < 3; a++) {
            assertEquals(e.getAsJsonArray("spacing").get(a).getAsDouble(), d.grid().spacing()[a], 1e-9, key + " spacing");
            if (e.has("origin")) {
                assertEquals(e.getAsJsonArray("origin").get(a).getAsDouble(), d.grid().origin()[a], 1e-6, key + " origin");
            }
        }
        for (Map.Entry<String, JsonElement> fe : e.getAsJsonObject("fields").entrySet()) {
            JsonObject f = fe.getValue().getAsJsonObject();
            FieldInfo info = d.field(fe.getKey());
            assertNotNull(info, key + " has field " + fe.getKey());
            Volume v = d.read(fe.getKey(), 0, LoadProgress.NONE);
            if (statistics) {
                assertEquals(f.get("type").getAsString(), info.type().cName(), key + " " + fe.getKey() + " type");
                assertEquals(f.get("min").getAsDouble(), v.min(), 1e-6 * Math.max(1, Math.abs(f.get("min").getAsDouble())), key + " min");
                assertEquals(f.get("max").getAsDouble(), v.max(), 1e-6 * Math.max(1, Math.abs(f.get("max").getAsDouble())), key + " max");
                double sum = 0;
                long nonzero = 0;
                for (float x : v.values()) {
                    sum += x;
                    nonzero += x != 0 ? 1 : 0;
                }
                double mean = f.get("mean").getAsDouble();
                assertEquals(mean, sum / v.voxelCount(), 1e-5 * Math.max(1, Math.abs(mean)), key + " " + fe.getKey() + " mean");
                assertEquals(f.get("nonzero_fraction").getAsDouble(), nonzero / (double) v.voxelCount(), 1e-5, key + " nonzero");
            }
        }
    }

    @Test
    void everySharedVtiMatchesWhatVtkRead() throws IOException {
        JsonObject expected = TestData.expected();
        int checked = 0;
        for (String key : expected.keySet()) {
            if (!key.endsWith(".vti")) {
                continue;
            }
            Dataset d = VolumeIO.open(TestData.dataset(key));
            assertEquals("vti", d.format(), key);
            assertEquals(1, d.steps());
            assertMatchesExpected(key, d, expected.getAsJsonObject(key), true);
            checked++;
        }
        assertEquals(18, checked, "8 files in vti/ and 10 steps of the two series");
    }

    @Test
    void fourStentEncodingsDecodeToTheFldValues() throws IOException {
        float[] fld = AvsReader.read(TestData.dataset("fld/stent-ct.fld"), LoadProgress.NONE).values();
        for (String f : List.of("stent-appended-raw", "stent-appended-base64-zlib", "stent-inline-base64", "stent-inline-zlib-uint64")) {
            Volume v = VolumeIO.read(TestData.dataset("vti/" + f + ".vti"));
            assertArrayEquals(fld, v.values(), f);
        }
        Volume ascii = VolumeIO.read(TestData.dataset("vti/headsq-ascii.vti"));
        assertArrayEquals(AvsReader.read(TestData.dataset("fld/headsq-ct.fld"), LoadProgress.NONE).values(), ascii.values(), "headsq ascii");
    }

    @Test
    void multiFieldFileOffersEachArrayAndSkipsTheMasksForTheDefault() throws IOException {
        Dataset d = VolumeIO.open(TestData.dataset("vti/mni-tissues.vti"));
        assertEquals(List.of("t1", "gm", "wm"), d.fields().stream().map(FieldInfo::name).toList());
        assertEquals("t1", d.defaultField());
        Dataset step = VolumeIO.open(TestData.dataset("series/impact-a/pv_insitu_64x64x64_14533.vti"));
        assertEquals("prs", step.defaultField());
        assertTrue(step.field("vtkGhostType").bookkeeping());
    }

    private static double[] ramp(int n, double scale, double offset) {
        double[] v = new double[n];
        for (int i = 0; i < n; i++) {
            v[i] = Math.floor((i * 37 % 101) * scale + offset);
        }
        return v;
    }

    @Test
    void everyEncodingCompressorHeaderAndByteOrderRoundTrips() throws IOException {
        int nx = 7;
        int ny = 5;
        int nz = 3;
        int n = nx * ny * nz;
        double[] shorts = ramp(n, 300, -15000);
        double[] floats = new double[n];
        for (int i = 0; i < n; i++) {
            floats[i] = Math.sin(i * 0.37) * 1e-3 + i;
        }
        double[] vec = new double[3 * n];
        for (int i = 0; i < vec.length; i++) {
            vec[i] = (i % 3 == 0 ? 3 : i % 3 == 1 ? 4 : 12) * (1 + i / 3);
        }
        int files = 0;
        for (VtiWriter.Encoding enc : VtiWriter.Encoding.values()) {
            for (VtiWriter.Compressor comp : VtiWriter.Compressor.values()) {
                if (enc == VtiWriter.Encoding.ASCII && comp != VtiWriter.Compressor.NONE) {
                    continue;
                }
                for (boolean u64 : new boolean[] {false, true}) {
                    for (ByteOrder order : new ByteOrder[] {ByteOrder.LITTLE_ENDIAN, ByteOrder.BIG_ENDIAN}) {
                        VtiWriter w = new VtiWriter().dims(nx, ny, nz);
                        w.encoding = enc;
                        w.compressor = comp;
                        w.uint64 = u64;
                        w.order = order;
                        w.blockSize = 64; // several blocks and a short last one
                        w.add("s", DataType.SHORT, 1, shorts).add("f", DataType.DOUBLE, 1, floats).add("v", DataType.FLOAT, 3, vec);
                        String label = enc + " " + comp + " " + (u64 ? "UInt64" : "UInt32") + " " + order;
                        Path f = w.write(tmp.resolve("rt" + files++ + ".vti"));
                        Dataset d = VolumeIO.open(f);
                        assertEquals(List.of("s", "f", "v:0", "v:1", "v:2", "v:magnitude"),
                                d.fields().stream().map(FieldInfo::name).toList(), label);
                        assertArrayEquals(floats(shorts), d.read("s", 0, LoadProgress.NONE).values(), label);
                        assertArrayEquals(floats(floats), d.read("f", 0, LoadProgress.NONE).values(), label);
                        float[] y = d.read("v:1", 0, LoadProgress.NONE).values();
                        float[] mag = d.read("v:magnitude", 0, LoadProgress.NONE).values();
                        for (int i = 0; i < n; i++) {
                            assertEquals(4f * (1 + i), y[i], label);
                            assertEquals(13f * (1 + i), mag[i], 1e-3f * (1 + i), label);
                        }
                    }
                }
            }
        }
        assertEquals(2 * 2 + 3 * 4 * 2 * 2, files, "ascii uncompressed, the three binary encodings with each compressor, each header type and byte order");
    }

    @Test
    void everyScalarTypeDecodes() throws IOException {
        for (DataType t : DataType.values()) {
            double[] v = switch (t) {
                case CHAR -> new double[] {-128, -1, 0, 127};
                case BYTE -> new double[] {0, 1, 200, 255};
                case SHORT -> new double[] {-32768, -1, 7, 32767};
                case USHORT -> new double[] {0, 1, 40000, 65535};
                case INT -> new double[] {-2000000, -1, 7, 16777216};
                case UINT -> new double[] {0, 1, 3000000000.0, 4294967295.0};
                case LONG -> new double[] {-4096, -1, 7, 1L << 40};
                case ULONG -> new double[] {0, 1, 7, 1L << 50};
                case FLOAT -> new double[] {-1.5, 0, 0.25, 3e30};
                case DOUBLE -> new double[] {-1e-3, 0, 0.5, 1e20};
            };
            VtiWriter w = new VtiWriter().dims(2, 2, 1).add("a", t, 1, v);
            w.order = ByteOrder.BIG_ENDIAN;
            Volume back = VolumeIO.read(w.write(tmp.resolve("t-" + t + ".vti")));
            assertEquals(t, back.type(), t.name());
            for (int i = 0; i < 4; i++) {
                assertEquals((float) v[i], back.values()[i], Math.ulp((float) v[i]), t + " value " + i);
            }
        }
    }

    @Test
    void extentNotAtZeroAndDirectionPlaceTheGrid() throws IOException {
        VtiWriter w = new VtiWriter();
        w.extent = new long[] {2, 4, -1, 0, 5, 5};
        w.origin = new double[] {10, 20, 30};
        w.spacing = new double[] {0.5, 2, 3};
        // axes permuted: grid x runs along world y, grid y along world -x, grid z along world z
        w.direction = new double[] {0, -1, 0, 1, 0, 0, 0, 0, 1};
        w.add("a", DataType.BYTE, 1, ramp(6, 1, 0));
        Dataset d = VolumeIO.open(w.write(tmp.resolve("ext.vti")));
        Grid g = d.grid();
        assertArrayEquals(new int[] {3, 2, 1}, g.dims());
        // VTK's origin is index (0, 0, 0): the first point (2, -1, 5) lies at origin + D (2 * 0.5, -1 * 2, 5 * 3)
        assertArrayEquals(new double[] {10 + 2, 20 + 1, 30 + 15}, g.origin(), 1e-12);
        assertArrayEquals(w.direction, g.direction(), 0);
        assertArrayEquals(new double[] {10 + 2 - 2, 20 + 1 + 0.5 * 2, 45}, g.worldFromVoxel(2, 1, 0), 1e-12);
    }

    /**
     * A Direction that is scaled or sheared places the grid as VTK does (world = origin + D (i sx, j sy, k sz)), made
     * orthogonal as the other formats' affines are: a scale becomes spacing, a shear is taken out of the later axes.
     */
    @Test
    void aScaledOrShearedDirectionOpensAsTheOtherFormatsAffines() throws IOException {
        VtiWriter w = new VtiWriter();
        w.extent = new long[] {0, 1, 0, 1, 0, 1};
        w.spacing = new double[] {1, 0.5, 3};
        w.direction = new double[] {2, 0, 0, 0, 2, 0, 0, 0, 2};
        w.add("a", DataType.BYTE, 1, ramp(8, 1, 0));
        Grid scaled = VolumeIO.open(w.write(tmp.resolve("scaled.vti"))).grid();
        assertArrayEquals(new double[] {2, 1, 6}, scaled.spacing(), 1e-12);
        assertArrayEquals(Grid.identity(), scaled.direction(), 1e-12);
        // grid y leans along world x: the first axis is kept, the second made orthogonal to it (its length kept)
        w.direction = new double[] {1, 1, 0, 0, 1, 0, 0, 0, 1};
        Grid sheared = VolumeIO.open(w.write(tmp.resolve("sheared.vti"))).grid();
        assertArrayEquals(new double[] {1, 0.5 * Math.sqrt(2), 3}, sheared.spacing(), 1e-12);
        assertArrayEquals(Grid.identity(), sheared.direction(), 1e-12);
        // the same numbers as NRRD's space directions give the same grid
        assertArrayEquals(Grid.fromAffine(new int[] {2, 2, 2}, new double[] {1, 0.5, 0, 0, 0.5, 0, 0, 0, 3}, new double[3]).spacing(),
                sheared.spacing(), 1e-12);
        // a singular one is still refused, naming the file
        w.direction = new double[] {1, 1, 0, 0, 0, 0, 0, 0, 1};
        Path singular = w.write(tmp.resolve("singular.vti"));
        IOException e = org.junit.jupiter.api.Assertions.assertThrows(IOException.class, () -> VolumeIO.open(singular));
        assertTrue(e.getMessage().startsWith(singular + ": "), e.getMessage());
    }

    /**
     * A negative spacing, as VTK reads it: the points of that axis run the other way (VTK: spacing (2, -3, 4), point
     * (0, 2, 0) at y = 20 - 6 = 14), here as a positive spacing along that axis's direction turned round; a zero one is
     * still refused.
     */
    @Test
    void aNegativeSpacingRunsThatAxisTheOtherWayAsVtkPlacesIt() throws IOException {
        VtiWriter w = new VtiWriter();
        w.extent = new long[] {0, 3, 0, 2, 0, 1};
        w.spacing = new double[] {2, -3, 4};
        w.origin = new double[] {10, 20, 30};
        w.add("a", DataType.BYTE, 1, ramp(24, 1, 0));
        Grid g = VolumeIO.open(w.write(tmp.resolve("negative.vti"))).grid();
        assertArrayEquals(new double[] {2, 3, 4}, g.spacing(), 0);
        assertArrayEquals(new double[] {10, 14, 30}, g.worldFromVoxel(0, 2, 0), 1e-12);
        assertArrayEquals(new double[] {16, 20, 34}, g.worldFromVoxel(3, 0, 1), 1e-12);
        w.spacing = new double[] {2, 0, 4};
        Path zero = w.write(tmp.resolve("zero.vti"));
        IOException e = org.junit.jupiter.api.Assertions.assertThrows(IOException.class, () -> VolumeIO.open(zero));
        assertTrue(e.getMessage().startsWith(zero + ": "), e.getMessage());
    }

    /** A bit mask or a string array beside the numbers (as VTK writes them) is left out and the numbers read; alone, said. */
    @Test
    void anArrayOfBitsOrStringsIsLeftOutAndTheOthersRead() throws IOException {
        String head = """
                <?xml version="1.0"?>
                <VTKFile type="ImageData" version="1.0" byte_order="LittleEndian">
                <ImageData WholeExtent="0 1 0 1 0 1" Origin="0 0 0" Spacing="1 1 1">
                <Piece Extent="0 1 0 1 0 1">
                <PointData>
                """;
        String mask = "<DataArray type=\"Bit\" Name=\"mask\" format=\"ascii\">1 0 1 0 1 0 1 0</DataArray>\n";
        String tail = "</PointData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
        Path both = java.nio.file.Files.writeString(tmp.resolve("bits.vti"), head + mask
                + "<DataArray type=\"Float32\" Name=\"s\" format=\"ascii\">0 1 2 3 4 5 6 7</DataArray>\n" + tail);
        Dataset d = VolumeIO.open(both);
        assertEquals(List.of("s"), d.fields().stream().map(FieldInfo::name).toList());
        assertArrayEquals(new float[] {0, 1, 2, 3, 4, 5, 6, 7}, d.read("s", 0, LoadProgress.NONE).values());
        Path only = java.nio.file.Files.writeString(tmp.resolve("only-bits.vti"), head + mask + tail);
        IOException e = org.junit.jupiter.api.Assertions.assertThrows(IOException.class, () -> VolumeIO.open(only));
        assertEquals(only + ": the image data has no point-data arrays of numbers, only mask (Bit)", e.getMessage());
    }

    private static float[] floats(double[] d) {
        float[] f = new float[d.length];
        for (int i = 0; i < d.length; i++) {
            f[i] = (float) d[i];
        }
        return f;
    }

    /** An inline ascii VTI of 2 x 2 x 1 points with {@code pointData} inside its PointData and {@code around} before it in the Piece. */
    private Path asciiVti(String name, String around, String pointData) throws IOException {
        String x = "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
                + "<ImageData WholeExtent=\"0 1 0 1 0 0\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n"
                + "<FieldData><DataArray type=\"Float32\" Name=\"time\" NumberOfTuples=\"1\" format=\"ascii\">7</DataArray></FieldData>\n"
                + "<Piece Extent=\"0 1 0 1 0 0\">\n" + around + "<PointData>\n" + pointData + "</PointData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
        return write(name, x.getBytes(StandardCharsets.US_ASCII));
    }

    private static String ascii(String arrayName, String attributes, String values) {
        return "<DataArray type=\"Float32\" Name=\"" + arrayName + "\" " + attributes + " format=\"ascii\">" + values + "</DataArray>\n";
    }

    @Test
    void otherElementsAndNestedOnesArePassedOver() throws IOException {
        // FieldData and CellData arrays, and an information key nested in the first point array (as VTK writes them)
        String cells = "<CellData>" + ascii("cells", "", "5 5") + "</CellData>\n";
        String first = "<DataArray type=\"Float32\" Name=\"a\" format=\"ascii\">1 2 3 4"
                + "<InformationKey name=\"L2_NORM_RANGE\" location=\"vtkDataArray\"><Value>1</Value><Value>4</Value></InformationKey>"
                + "</DataArray>\n";
        Path f = asciiVti("nested.vti", cells, first + ascii("b", "", "10 20 30 40"));
        Dataset d = VolumeIO.open(f);
        assertEquals(List.of("a", "b"), d.fields().stream().map(FieldInfo::name).toList());
        assertArrayEquals(new float[] {10, 20, 30, 40}, d.read("b", 0, LoadProgress.NONE).values());
        assertArrayEquals(new float[] {1, 2, 3, 4}, d.read("a", 0, LoadProgress.NONE).values());
    }

    @Test
    void componentsFromOneToSixtyFour() throws IOException {
        Path one = asciiVti("c1.vti", "", ascii("a", "NumberOfComponents=\"1\"", "1 2 3 4"));
        assertArrayEquals(new float[] {1, 2, 3, 4}, VolumeIO.open(one).readDefault(LoadProgress.NONE).values());
        StringBuilder many = new StringBuilder();
        for (int i = 0; i < 4 * 64; i++) {
            many.append(i % 64 == 0 ? 1 : 0).append(' ');
        }
        Path sixtyFour = asciiVti("c64.vti", "", ascii("a", "NumberOfComponents=\"64\"", many.toString()));
        assertEquals(65, VolumeIO.open(sixtyFour).fields().size(), "64 components and the magnitude");
        assertTrue(fails(asciiVti("c65.vti", "", ascii("a", "NumberOfComponents=\"65\"", "1"))).getMessage().contains("65"));
        assertTrue(fails(asciiVti("c0.vti", "", ascii("a", "NumberOfComponents=\"0\"", "1"))).getMessage().contains("0"));
    }

    @Test
    void asciiValuesUpToSixtyFourCharacters() throws IOException {
        String long64 = "1." + "0".repeat(61) + "1"; // 64 characters
        assertEquals(64, long64.length());
        Path ok = asciiVti("v64.vti", "", ascii("a", "", long64 + " 2 3 4"));
        assertArrayEquals(new float[] {1, 2, 3, 4}, VolumeIO.open(ok).readDefault(LoadProgress.NONE).values());
        // 65 characters: refused (65 were accepted once, only 66 refused)
        Path tooLong = asciiVti("v65.vti", "", ascii("a", "", long64 + "0 2 3 4"));
        assertTrue(fails(tooLong).getMessage().contains("longer than 64 characters"));
    }

    @Test
    void asciiSpecialValuesInTheSpellingsOfCAndNumpy() throws IOException {
        // glibc's printf and numpy write nan, -nan, inf and -inf; Java's own NaN and Infinity are read too. A volume
        // holds its smallest finite value where the data is not finite, and counts them.
        Volume c = VolumeIO.open(asciiVti("special.vti", "", ascii("a", "", "nan -inf 5 INF"))).readDefault(LoadProgress.NONE);
        assertEquals(3, c.nonFiniteCount(), "nan, -inf and INF read as not finite");
        assertArrayEquals(new float[] {5, 5, 5, 5}, c.values());
        Volume j = VolumeIO.open(asciiVti("java.vti", "", ascii("a", "", "-nan Infinity 2 1e3"))).readDefault(LoadProgress.NONE);
        assertEquals(2, j.nonFiniteCount());
        assertArrayEquals(new float[] {2, 2, 2, 1000}, j.values());
        // anything else is still refused, by name, and so is nan in an array of integers
        assertTrue(fails(asciiVti("word.vti", "", ascii("a", "", "1 2 infinite 4"))).getMessage().contains("'infinite'"));
        Path ints = asciiVti("ints.vti", "", ascii("a", "", "1 2 nan 4").replace("type=\"Float32\"", "type=\"Int16\""));
        assertTrue(Files.readString(ints).contains("Int16"), "the test made an Int16 array");
        assertTrue(fails(ints).getMessage().endsWith("array 'a' of integers has the value 'nan'"), fails(ints).getMessage());
        // and a value the declared integer type cannot hold: beyond its range, or a fraction; the ends themselves are read
        String[][] cases = {{"UInt8", "0 255 300 1", "300"}, {"UInt8", "0 -1 2 3", "-1"}, {"Int16", "1 1.5 2 3", "1.5"},
            {"Int8", "-128 127 128 0", "128"}, {"UInt16", "0 65535 65536 0", "65536"}};
        for (String[] k : cases) {
            Path bad = asciiVti("range-" + k[0] + k[2] + ".vti", "", ascii("a", "", k[1]).replace("type=\"Float32\"", "type=\"" + k[0] + "\""));
            String m = fails(bad).getMessage();
            assertTrue(m.startsWith(bad + ": array 'a' of type ") && m.endsWith(" has the value '" + k[2] + "', which that type cannot hold"), m);
        }
        Volume ends = VolumeIO.open(asciiVti("ends.vti", "", ascii("a", "", "-128 127 0 5").replace("type=\"Float32\"", "type=\"Int8\"")))
                .readDefault(LoadProgress.NONE);
        assertArrayEquals(new float[] {-128, 127, 0, 5}, ends.values());
    }

    @Test
    void anExtentEmptyAlongAnAxisIsNamed() throws IOException {
        String x = text(small()).replace("WholeExtent=\"0 3 0 3 0 3\"", "WholeExtent=\"0 3 2 1 0 3\"");
        assertTrue(x.contains("0 3 2 1 0 3"), "the test replaced the extent");
        assertTrue(fails(write("empty.vti", x.getBytes(StandardCharsets.ISO_8859_1))).getMessage().contains("is empty along axis 2"));
    }

    @Test
    void brokenXmlSaysWhatAndOnWhichLine() throws IOException {
        Path f = asciiVti("broken.vti", "", ascii("a", "", "1 2 3 4").replace("</DataArray>", "</DataArra>"));
        String m = fails(f).getMessage();
        assertTrue(m.endsWith("(line 7)"), m);
        assertFalse(m.contains("Message:") || m.contains("ParseError"), m);
    }

    @Test
    void theAppendedDataIsFoundAcrossTheReadersWindows() throws IOException {
        // the "<AppendedData" tag placed across the 64 kB window of the search, ending on its last byte, and at its start
        VtiWriter w = small();
        String x = text(w);
        int tag = x.indexOf("<AppendedData");
        int after = x.indexOf('>', x.indexOf("<VTKFile")) + 1;
        for (int target : new int[] {(1 << 16) - 5, (1 << 16) - 13, 1 << 16, (1 << 17) - 12}) {
            int pad = target - tag - 7;
            String padded = x.substring(0, after) + "<!--" + "x".repeat(pad) + "-->" + x.substring(after);
            assertEquals(target, padded.indexOf("<AppendedData"), "the tag's place");
            Path f = write("pad" + target + ".vti", padded.getBytes(StandardCharsets.ISO_8859_1));
            assertArrayEquals(VolumeIO.open(w.write(tmp.resolve("plain.vti"))).readDefault(LoadProgress.NONE).values(),
                    VolumeIO.open(f).readDefault(LoadProgress.NONE).values(), "tag at " + target);
        }
    }

    // ---- faults: one line naming the file and the problem

    private FileFormatException fails(Path f) {
        FileFormatException e = assertThrows(FileFormatException.class, () -> VolumeIO.open(f).readDefault(LoadProgress.NONE));
        assertTrue(e.getMessage().startsWith(f.toString()), e.getMessage());
        assertFalse(e.getMessage().contains("\n"), e.getMessage());
        return e;
    }

    private Path write(String name, byte[] bytes) throws IOException {
        return Files.write(tmp.resolve(name), bytes);
    }

    private static VtiWriter small() {
        return new VtiWriter().dims(4, 4, 4).add("a", DataType.SHORT, 1, ramp(64, 10, 0));
    }

    private static String text(VtiWriter w) throws IOException {
        return new String(w.bytes(), StandardCharsets.ISO_8859_1);
    }

    @Test
    void anotherDatasetTypeIsNamed() throws IOException {
        VtiWriter w = small();
        w.vtkType = "PolyData";
        assertTrue(fails(w.write(tmp.resolve("poly.vti"))).getMessage().contains("is VTK PolyData, not ImageData"));
    }

    @Test
    void unknownCompressorTypeAndEncodingAreNamed() throws IOException {
        VtiWriter w = small();
        w.compressor = VtiWriter.Compressor.ZLIB;
        String s = text(w);
        assertTrue(fails(write("c.vti", s.replace("vtkZLibDataCompressor", "vtkZstdDataCompressor").getBytes(StandardCharsets.ISO_8859_1)))
                .getMessage().contains("unknown compressor 'vtkZstdDataCompressor'"));
        String plain = text(small());
        assertTrue(fails(write("t.vti", plain.replace("\"Int16\"", "\"Int12\"").getBytes(StandardCharsets.ISO_8859_1)))
                .getMessage().contains("unknown type 'Int12'"));
        assertTrue(fails(write("e.vti", plain.replace("encoding=\"raw\"", "encoding=\"hex\"").getBytes(StandardCharsets.ISO_8859_1)))
                .getMessage().contains("unknown appended data encoding"));
        assertTrue(fails(write("h.vti", plain.replace("\"UInt32\"", "\"UInt16\"").getBytes(StandardCharsets.ISO_8859_1)))
                .getMessage().contains("unknown header_type 'UInt16'"));
    }

    @Test
    void truncatedAppendedDataGivesExpectedAndFoundBytes() throws IOException {
        byte[] b = small().bytes();
        String s = new String(b, StandardCharsets.ISO_8859_1);
        int start = s.indexOf('_', s.indexOf("<AppendedData")) + 1;
        byte[] cut = Arrays.copyOf(b, start + 4 + 50);
        String m = fails(write("cut.vti", cut)).getMessage();
        assertTrue(m.contains("truncated data") && m.contains("128"), m);
    }

    @Test
    void arrayShorterThanItsExtent() throws IOException {
        VtiWriter w = new VtiWriter().dims(4, 4, 4).add("a", DataType.SHORT, 1, ramp(60, 10, 0));
        assertTrue(fails(w.write(tmp.resolve("short.vti"))).getMessage().contains("holds 120 bytes, shorter than the 128 its extent needs"));
        VtiWriter z = new VtiWriter().dims(4, 4, 4).add("a", DataType.SHORT, 1, ramp(60, 10, 0));
        z.compressor = VtiWriter.Compressor.LZ4;
        assertTrue(fails(z.write(tmp.resolve("shortz.vti"))).getMessage().contains("shorter than the 128 its extent needs"));
        VtiWriter a = new VtiWriter().dims(4, 4, 4).add("a", DataType.SHORT, 1, ramp(60, 10, 0));
        a.encoding = VtiWriter.Encoding.ASCII;
        assertTrue(fails(a.write(tmp.resolve("shorta.vti"))).getMessage().contains("has 60 values, shorter than the 64"));
    }

    @Test
    void corruptCompressedBlocksAreReportedForEachCompressor() throws IOException {
        for (VtiWriter.Compressor c : List.of(VtiWriter.Compressor.ZLIB, VtiWriter.Compressor.LZ4, VtiWriter.Compressor.LZMA)) {
            VtiWriter w = small();
            w.compressor = c;
            byte[] b = w.bytes();
            String s = new String(b, StandardCharsets.ISO_8859_1);
            int data = s.indexOf('_', s.indexOf("<AppendedData")) + 1 + 4 * 4; // past the header of one block
            for (int i = data; i < data + 12; i++) {
                b[i] ^= (byte) 0x5A;
            }
            String m = fails(write("bad-" + c + ".vti", b)).getMessage();
            assertTrue(m.contains("corrupt " + c.name().toLowerCase(java.util.Locale.ROOT) + " block 0 of array 'a'"), m);
        }
    }

    @Test
    void blockSizesBeyondTheFileAreRefusedBeforeReading() throws IOException {
        VtiWriter w = small();
        w.compressor = VtiWriter.Compressor.ZLIB;
        byte[] b = w.bytes();
        String s = new String(b, StandardCharsets.ISO_8859_1);
        int at = s.indexOf('_', s.indexOf("<AppendedData")) + 1;
        // the compressed size of block 0 claims a gigabyte
        java.nio.ByteBuffer.wrap(b, at + 12, 4).order(ByteOrder.LITTLE_ENDIAN).putInt(1 << 30);
        String m = fails(write("big.vti", b)).getMessage();
        assertTrue(m.contains("claims") || m.contains("the file has"), m);
        java.nio.ByteBuffer.wrap(b, at, 4).order(ByteOrder.LITTLE_ENDIAN).putInt(Integer.MAX_VALUE);
        assertTrue(fails(write("blocks.vti", b)).getMessage().contains("compressed blocks, more than the file can hold"));
    }

    @Test
    void dimsThatOverflowAreRefusedBeforeAllocating() throws IOException {
        String s = text(small()).replace("0 3 0 3 0 3", "0 2000000 0 2000000 0 2000000");
        assertTrue(fails(write("huge.vti", s.getBytes(StandardCharsets.ISO_8859_1))).getMessage().contains("more voxels than a volume can hold"));
        String t = text(small()).replace("0 3 0 3 0 3", "0 1999 0 1999 0 499");
        assertTrue(fails(write("heap.vti", t.getBytes(StandardCharsets.ISO_8859_1))).getMessage().contains("needs"));
    }

    @Test
    void entityExpansionIsRefusedAtOnce() throws IOException {
        String bomb = "<?xml version=\"1.0\"?>\n<!DOCTYPE VTKFile [<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;\">"
                + "<!ENTITY c \"&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;\"><!ENTITY d \"&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;\">]>\n"
                + "<VTKFile type=\"ImageData\" version=\"0.1\"><ImageData WholeExtent=\"0 0 0 0 0 0\"><Piece Extent=\"0 0 0 0 0 0\">"
                + "<PointData><DataArray type=\"UInt8\" Name=\"&d;\" format=\"ascii\">1</DataArray></PointData></Piece></ImageData></VTKFile>";
        // refused for its DOCTYPE before any entity is expanded (no timing: the message says which); the expanded name
        // would be 10,000 a's, which a message quoting it would hold
        String m = fails(write("bomb.vti", bomb.getBytes(StandardCharsets.US_ASCII))).getMessage();
        assertTrue(m.contains("DOCTYPE") || m.contains("entity"), m);
        assertFalse(m.contains("aaaaaaaaaaa"), "nothing expanded: " + m);
    }

    @Test
    void notXmlAndOnePieceOnly() throws IOException {
        assertTrue(fails(write("junk.vti", "<VTKFile type=\"ImageData\"><ImageData".getBytes(StandardCharsets.US_ASCII)))
                .getMessage().contains("not well-formed XML"));
        String two = text(small()).replace("</Piece>", "</Piece><Piece Extent=\"0 3 0 3 0 3\"></Piece>");
        assertTrue(fails(write("two.vti", two.getBytes(StandardCharsets.ISO_8859_1))).getMessage().contains("2 pieces"));
    }

    @Test
    void aByteThatIsNotUtf8GivesOurOneLineAndNothingElseOnStderr() throws IOException {
        byte[] head = "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 0 0 0 0 0\"><Piece><PointData>"
                .getBytes(StandardCharsets.US_ASCII);
        byte[] bad = {(byte) 0xE2, 0x28, (byte) 0xA1};
        byte[] tail = "\" format=\"ascii\">1</DataArray></PointData></Piece></ImageData></VTKFile>".getBytes(StandardCharsets.US_ASCII);
        java.io.ByteArrayOutputStream b = new java.io.ByteArrayOutputStream();
        b.write(head);
        b.write("<DataArray type=\"UInt8\" Name=\"".getBytes(StandardCharsets.US_ASCII));
        b.write(bad);
        b.write(tail);
        Path f = write("utf8.vti", b.toByteArray());
        java.io.PrintStream saved = System.err;
        java.io.ByteArrayOutputStream err = new java.io.ByteArrayOutputStream();
        System.setErr(new java.io.PrintStream(err, true, StandardCharsets.UTF_8));
        try {
            assertTrue(fails(f).getMessage().contains("not UTF-8 text"));
        } finally {
            System.setErr(saved);
        }
        // the JDK's parser prints "[Fatal Error] ..." when it decodes a bad byte itself
        assertEquals("", err.toString(StandardCharsets.UTF_8), "nothing but the reader's message");
    }

    // ---- the header's elements and attributes, one by one

    /** An inline ascii VTI of 2 x 2 x 1 points: {@code imageData} is the ImageData element's inside. */
    private Path vti(String name, String imageData) throws IOException {
        String x = "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\">\n"
                + "<ImageData WholeExtent=\"0 1 0 1 0 0\">\n" + imageData + "</ImageData>\n</VTKFile>\n";
        return write(name, x.getBytes(StandardCharsets.US_ASCII));
    }

    private static String names(Dataset d) {
        return String.join(" ", d.fields().stream().map(FieldInfo::name).toList());
    }

    @Test
    void elementsAtAnyDepthInsideAnArrayAndAfterThePointDataAreNotArrays() throws IOException {
        // a DataArray nested two deep in array a (after a's values), an unknown element between a and b,
        // and a cell-data array after the point data: only a and b are point arrays, each with its own values
        String a = "<DataArray type=\"Float32\" Name=\"a\" format=\"ascii\">1 2 3 4"
                + "<InformationKey name=\"K\"><DataArray type=\"Float32\" Name=\"inner\" format=\"ascii\">9 9 9 9</DataArray>"
                + "</InformationKey></DataArray>\n";
        Path f = vti("deep.vti", "<Piece Extent=\"0 1 0 1 0 0\">\n<PointData>\n" + a + "<Note>n</Note>\n" + ascii("b", "", "10 20 30 40")
                + "</PointData>\n<CellData>" + ascii("cells", "", "5") + "</CellData>\n</Piece>\n");
        Dataset d = VolumeIO.open(f);
        assertEquals("a b", names(d));
        assertArrayEquals(new float[] {10, 20, 30, 40}, d.read("b", 0, LoadProgress.NONE).values());
        assertArrayEquals(new float[] {1, 2, 3, 4}, d.read("a", 0, LoadProgress.NONE).values());
    }

    @Test
    void asciiValuesAroundACommentAndPastTheExtentAreReadAsTheyStand() throws IOException {
        Path comment = asciiVti("comment.vti", "", ascii("a", "", "1 2 <!-- two more --> 3 4"));
        assertArrayEquals(new float[] {1, 2, 3, 4}, VolumeIO.open(comment).readDefault(LoadProgress.NONE).values());
        // more values than the extent needs: the first four are the field, the rest are not read
        Path extra = asciiVti("extra.vti", "", ascii("a", "", "1 2 3 4 5 6 "));
        assertArrayEquals(new float[] {1, 2, 3, 4}, VolumeIO.open(extra).readDefault(LoadProgress.NONE).values());
        // too few, followed by blank space and another array: counted within the array only
        Path few = asciiVti("few.vti", "", ascii("a", "", "1 2 3 \n ") + ascii("b", "", "7 8 9 10"));
        assertEquals(few + ": array 'a' has 3 values, shorter than the 4 its extent needs", fails(few).getMessage());
    }

    @Test
    void aStepOtherThanZeroOrAnUnknownFieldIsRefused() throws IOException {
        Path f = asciiVti("one.vti", "", ascii("a", "", "1 2 3 4"));
        Dataset d = VtiReader.open(f);
        assertEquals(f + ": has one time step, not step 1",
                assertThrows(FileFormatException.class, () -> d.read("a", 1, LoadProgress.NONE)).getMessage());
        assertEquals(f + ": no field 'b'", assertThrows(FileFormatException.class, () -> d.read("b", 0, LoadProgress.NONE)).getMessage());
    }

    @Test
    void theImageDataMustBeInsideTheVtkFileElement() throws IOException {
        Path f = write("outside.vti", ("<?xml version=\"1.0\"?>\n<Root><ImageData WholeExtent=\"0 0 0 0 0 0\"><Piece><PointData>"
                + ascii("a", "", "1") + "</PointData></Piece></ImageData></Root>\n").getBytes(StandardCharsets.US_ASCII));
        assertEquals(f + ": ImageData outside a VTKFile element", assertThrows(FileFormatException.class, () -> VtiReader.open(f)).getMessage());
    }

    @Test
    void thePieceExtentIsTheWholeExtentOrMissing() throws IOException {
        String points = "<PointData>\n" + ascii("a", "", "1 2 3 4") + "</PointData>\n";
        Path missing = vti("noextent.vti", "<Piece>\n" + points + "</Piece>\n");
        assertArrayEquals(new float[] {1, 2, 3, 4}, VolumeIO.open(missing).readDefault(LoadProgress.NONE).values());
        Path other = vti("other.vti", "<Piece Extent=\"0 1 0 0 0 0\">\n" + points + "</Piece>\n");
        assertEquals(other + ": the piece's Extent differs from the WholeExtent", fails(other).getMessage());
        // a piece without an Extent has the WholeExtent before it; a second ImageData that changes it is refused
        String x = "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\">\n<ImageData WholeExtent=\"0 1 0 1 0 0\">\n<Piece>\n" + points
                + "</Piece>\n</ImageData>\n<ImageData WholeExtent=\"0 3 0 3 0 3\"></ImageData>\n</VTKFile>\n";
        Path second = write("second.vti", x.getBytes(StandardCharsets.US_ASCII));
        assertEquals(second + ": the piece's Extent differs from the WholeExtent", fails(second).getMessage());
    }

    @Test
    void extentsAreWholeNumbersUpToTenToTheFifteen() throws IOException {
        // 1e15 is the largest index taken (the grid starts there, one voxel wide); 1e15 + 1 is refused
        String points = "<Piece>\n<PointData>\n" + ascii("a", "", "1 2") + "</PointData>\n</Piece>\n";
        String atLimit = "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\">\n<ImageData WholeExtent=\"1000000000000000 1000000000000000 0 1 0 0\">\n"
                + points + "</ImageData>\n</VTKFile>\n";
        Dataset d = VolumeIO.open(write("limit.vti", atLimit.getBytes(StandardCharsets.US_ASCII)));
        assertArrayEquals(new int[] {1, 2, 1}, d.grid().dims());
        assertEquals(1e15, d.grid().origin()[0], 0);
        assertArrayEquals(new float[] {1, 2}, d.readDefault(LoadProgress.NONE).values());
        Path over = write("over.vti", atLimit.replace("1000000000000000 1000000000000000", "1000000000000000 1000000000000001")
                .getBytes(StandardCharsets.US_ASCII));
        assertEquals(over + ": WholeExtent needs whole numbers: '1000000000000000 1000000000000001 0 1 0 0'", fails(over).getMessage());
    }

    @Test
    void theUnknownAppendedEncodingQuotesItsStartTagOnly() throws IOException {
        Path f = write("hex.vti", text(small()).replace("encoding=\"raw\"", "encoding=\"hex\"").getBytes(StandardCharsets.ISO_8859_1));
        assertEquals(f + ": unknown appended data encoding in <AppendedData encoding=\"hex\"> (raw or base64)", fails(f).getMessage());
    }

    @Test
    void xmlFaultsGiveTheParsersWordsAndTheLine() throws IOException {
        Path f = asciiVti("broken.vti", "", ascii("a", "", "1 2 3 4").replace("</DataArray>", "</DataArra>"));
        String m = fails(f).getMessage();
        String prefix = f + ": not well-formed XML: ";
        assertTrue(m.startsWith(prefix) && m.endsWith(" (line 7)"), m);
        String words = m.substring(prefix.length(), m.length() - " (line 7)".length());
        // the JDK's text on the mismatched end tag, without its "ParseError at" prefix
        assertTrue(words.contains("DataArray") && words.contains("end-tag"), words);
        assertFalse(words.contains("UTF-8"), words);
        // a message that starts with the JDK's "Message:" loses it; one without it is kept whole
        assertEquals("bad thing", VtiReader.xmlMessage(new javax.xml.stream.XMLStreamException("Message: bad thing")));
        assertEquals("no prefix here", VtiReader.xmlMessage(new javax.xml.stream.XMLStreamException("no  prefix\nhere")));
    }

    @Test
    void theBytesAnAsciiArrayNeedsAreItsTuplesAndTheFieldPickedFromThem() {
        // floats: 10 voxels of 3 components, then the 10 of the field
        assertEquals(4 * 30 + 4 * 10, VtiReader.asciiBytes(10, 3));
        assertEquals(4 * 35 + 4 * 5, VtiReader.asciiBytes(5, 7));
    }

    @Test
    void asciiTuplesUpToTheLargestArrayAreCheckedAgainstTheHeapBeforeAllocating() throws IOException {
        // 7 components of 306783377 voxels are 2147483639 values, the largest array: counted, then refused
        // for the heap before anything is allocated; one voxel more is refused for the count
        long max = volvis.volume.MemoryBudget.MAX_ARRAY_LENGTH;
        assertEquals(0, max % 7);
        long nx = max / 7;
        String x = "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\">\n<ImageData WholeExtent=\"0 " + (nx - 1) + " 0 0 0 0\">\n<Piece>\n"
                + "<PointData>\n" + ascii("v", "NumberOfComponents=\"7\"", "1 2 3") + "</PointData>\n</Piece>\n</ImageData>\n</VTKFile>\n";
        Path atMost = write("most.vti", x.getBytes(StandardCharsets.US_ASCII));
        String m = fails(atMost).getMessage();
        assertTrue(m.startsWith(atMost + ": " + nx + " x 1 x 1 voxels need"), m);
        Path over = write("over7.vti", x.replace("0 " + (nx - 1) + " 0 0", "0 " + nx + " 0 0").getBytes(StandardCharsets.US_ASCII));
        assertEquals(over + ": array 'v' has more values than VolVis can hold in ascii", fails(over).getMessage());
    }

    // ---- appended data: where it starts and how much the rest of the file can hold

    /** The position of the first byte after the appended data's '_' in {@code x}. */
    private static int appendedStart(String x) {
        return x.indexOf('_', x.indexOf("<AppendedData")) + 1;
    }

    @Test
    void theXmlBeforeTheAppendedDataMayBeSixtyFourMegabytes() throws IOException {
        // the tag at exactly 64 MiB is read (the XML before it padded by a comment); a byte further is refused
        VtiWriter w = small();
        String x = text(w);
        int after = x.indexOf('>', x.indexOf("<VTKFile")) + 1;
        byte[] head = x.substring(0, after).getBytes(StandardCharsets.ISO_8859_1);
        byte[] tail = x.substring(after).getBytes(StandardCharsets.ISO_8859_1);
        int tagInTail = x.indexOf("<AppendedData") - after;
        float[] expected = VolumeIO.open(w.write(tmp.resolve("plain.vti"))).readDefault(LoadProgress.NONE).values();
        for (int extra : new int[] {0, 1}) {
            int pad = (64 << 20) + extra - head.length - tagInTail - 7;
            byte[] b = new byte[head.length + pad + 7 + tail.length];
            System.arraycopy(head, 0, b, 0, head.length);
            System.arraycopy("<!--".getBytes(StandardCharsets.US_ASCII), 0, b, head.length, 4);
            Arrays.fill(b, head.length + 4, head.length + 4 + pad, (byte) 'x');
            System.arraycopy("-->".getBytes(StandardCharsets.US_ASCII), 0, b, head.length + 4 + pad, 3);
            System.arraycopy(tail, 0, b, head.length + pad + 7, tail.length);
            Path f = write("big" + extra + ".vti", b);
            b = null;
            if (extra == 0) {
                assertArrayEquals(expected, VolumeIO.open(f).readDefault(LoadProgress.NONE).values());
            } else {
                assertEquals(f + ": the XML before the appended data is larger than 64 MB", fails(f).getMessage());
            }
            Files.delete(f);
        }
    }

    @Test
    void anArrayThatStartsAtTheEndOfTheFileIsPastIt() throws IOException {
        String x = text(small());
        int rest = x.length() - appendedStart(x);
        // the offset changes the file's length and the data's start alike
        Path atEnd = write("atend.vti", x.replace("offset=\"0\"", "offset=\"" + rest + "\"").getBytes(StandardCharsets.ISO_8859_1));
        long size = Files.size(atEnd);
        assertEquals(atEnd + ": truncated data: array 'a' starts at byte " + size + ", past the end of the file (" + size + " bytes)",
                fails(atEnd).getMessage());
        Path lastByte = write("last.vti", x.replace("offset=\"0\"", "offset=\"" + (rest - 1) + "\"").getBytes(StandardCharsets.ISO_8859_1));
        assertEquals(lastByte + ": truncated data: the header of array 'a' ends early", fails(lastByte).getMessage());
    }

    @Test
    void rawAppendedDataAreCheckedAgainstTheBytesLeftInTheFile() throws IOException {
        byte[] b = small().bytes();
        int start = appendedStart(new String(b, StandardCharsets.ISO_8859_1));
        // the 4-byte header and the 128 bytes of data end the file: read; one byte less is refused before reading
        Path exact = write("exact.vti", Arrays.copyOf(b, start + 4 + 128));
        assertEquals(64, VolumeIO.open(exact).readDefault(LoadProgress.NONE).values().length);
        Path cut = write("cut1.vti", Arrays.copyOf(b, start + 4 + 127));
        assertEquals(cut + ": truncated data: array 'a' needs 128 bytes, the file has 127 left", fails(cut).getMessage());
    }

    @Test
    void base64AppendedDataAreCheckedAgainstWhatTheRestOfTheFileCanDecodeTo() throws IOException {
        VtiWriter w = small();
        w.encoding = VtiWriter.Encoding.APPENDED_BASE64;
        byte[] b = w.bytes();
        int start = appendedStart(new String(b, StandardCharsets.ISO_8859_1));
        // 100 characters decode to at most 75 bytes (3 more for a group the file cuts): 78, less the 4-byte header
        Path cut = write("cut64.vti", Arrays.copyOf(b, start + 100));
        assertEquals(cut + ": truncated data: array 'a' needs 128 bytes, the file has 74 left", fails(cut).getMessage());
    }

    @Test
    void base64AppendedDataThatEndAtTheClosingTagAreTruncated() throws IOException {
        // the header says 128 bytes, 60 follow, then the closing tag and enough text after it for the bound to pass
        VtiWriter w = small();
        w.encoding = VtiWriter.Encoding.APPENDED_BASE64;
        String x = text(w);
        int start = appendedStart(x);
        int end = x.indexOf("\n  </AppendedData>");
        byte[] payload = java.nio.ByteBuffer.allocate(64).order(ByteOrder.LITTLE_ENDIAN).putInt(128).array();
        String damaged = x.substring(0, start) + java.util.Base64.getEncoder().encodeToString(payload) + x.substring(end)
                + "<!--" + " ".repeat(200) + "-->\n";
        Path f = write("short64.vti", damaged.getBytes(StandardCharsets.ISO_8859_1));
        assertEquals(f + ": truncated data for 'a': 4 x 4 x 4 short need 128 bytes, found 60", fails(f).getMessage());
    }

    @Test
    void aVectorArrayIsCheckedForAllItsComponents() throws IOException {
        // 4 voxels of 3 floats need 48 bytes; the array holds 9 floats
        VtiWriter w = new VtiWriter().dims(2, 2, 1).add("v", DataType.FLOAT, 3, new double[9]);
        Path f = w.write(tmp.resolve("shortvec.vti"));
        assertEquals(f + ": array 'v' holds 36 bytes, shorter than the 48 its extent needs", fails(f).getMessage());
    }
}
