package volvis.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.TestData;
import volvis.volume.DataType;
import volvis.volume.Phantoms;
import volvis.volume.Volume;

class AvsReaderTest {
    @TempDir
    Path tmp;

    @Test
    void everySharedFldMatchesWhatVtkRead() throws IOException {
        Path dir = TestData.dataset("fld");
        JsonObject expected = TestData.expected();
        int checked = 0;
        try (Stream<Path> files = Files.list(dir)) {
            for (Path f : files.filter(p -> p.toString().endsWith(".fld")).sorted().toList()) {
                JsonObject e = expected.getAsJsonObject("fld/" + f.getFileName());
                Volume v = VolumeIO.read(f);
                JsonArray dims = e.getAsJsonArray("dims");
                assertArrayEquals(new int[] {dims.get(0).getAsInt(), dims.get(1).getAsInt(), dims.get(2).getAsInt()}, v.dims(), f.toString());
                JsonArray sp = e.getAsJsonArray("spacing");
                for (int a = 0; a < 3; a++) {
                    assertEquals(sp.get(a).getAsDouble(), v.spacing()[a], 1e-9, f + " spacing " + a);
                }
                Map.Entry<String, com.google.gson.JsonElement> field = e.getAsJsonObject("fields").entrySet().iterator().next();
                JsonObject fe = field.getValue().getAsJsonObject();
                assertEquals(fe.get("min").getAsDouble(), v.min(), 1e-6, f + " min");
                assertEquals(fe.get("max").getAsDouble(), v.max(), 1e-6, f + " max");
                assertEquals(fe.get("type").getAsString(), v.type().label(), f + " type");
                double sum = 0;
                long nonzero = 0;
                for (float x : v.values()) {
                    sum += x;
                    if (x != 0) {
                        nonzero++;
                    }
                }
                assertEquals(fe.get("mean").getAsDouble(), sum / v.voxelCount(), 1e-5 * Math.max(1, fe.get("mean").getAsDouble()), f + " mean");
                assertEquals(fe.get("nonzero_fraction").getAsDouble(), nonzero / (double) v.voxelCount(), 1e-5, f + " nonzero");
                checked++;
            }
        }
        assertEquals(6, checked, "all six shared .fld files");
    }

    @Test
    void writerAndReaderRoundTripEveryType() throws IOException {
        // a small volume, and one of 72000 samples: more than the writer's 64 KB buffer holds even of bytes
        for (int[] dims : new int[][] {{3, 4, 2}, {50, 40, 36}}) {
            for (DataType t : java.util.Arrays.stream(DataType.values()).filter(DataType::isAvs).toList()) {
                float[] vals = new float[dims[0] * dims[1] * dims[2]];
                for (int i = 0; i < vals.length; i++) {
                    vals[i] = t == DataType.FLOAT ? i * 0.25f - 2 : (t == DataType.SHORT || t == DataType.INT ? i * 3 % 200 - 20 : i * 7 % 250);
                }
                Volume v = new Volume("rt", t, dims, new double[] {0.5, 2, 1.5}, new double[] {1, -2, 3}, vals);
                Path f = tmp.resolve("rt-" + t.label() + "-" + vals.length + ".fld");
                AvsWriter.write(v, f, "round trip");
                Volume back = VolumeIO.read(f);
                assertEquals(t, back.type());
                assertArrayEquals(vals, back.values(), t.label());
                assertArrayEquals(v.spacing(), back.spacing(), 1e-12);
                assertArrayEquals(v.origin(), back.origin(), 1e-12);
            }
        }
    }

    @Test
    void theWriterPutsIntegralExtentsBareBelow1e15AndOthersAsJavaDoubles() throws IOException {
        Volume v = new Volume("x", DataType.BYTE, new int[] {2, 2, 2}, new double[] {1, 0.5, 1}, new double[] {-7, 0.25, 1e15}, new float[8]);
        Path f = tmp.resolve("ext.fld");
        AvsWriter.write(v, f, null);
        String text = Files.readString(f, StandardCharsets.ISO_8859_1);
        assertTrue(text.contains("\nmin_ext=-7 0.25 1.0E15\n") && text.contains("\nmax_ext=-6 0.75 1.000000000000001E15\n"), text);
        Volume small = new Volume("x", DataType.BYTE, new int[] {2, 2, 2}, new double[] {1, 1, 1}, new double[] {0, 0, 999999999999998.0}, new float[8]);
        AvsWriter.write(small, f, null);
        assertTrue(Files.readString(f, StandardCharsets.ISO_8859_1).contains("\nmax_ext=1 1 999999999999999\n"));
    }

    @Test
    void generatedDatasetsInTheRepositoryAreTheGeneratorsOutput() throws IOException {
        Volume head = VolumeIO.read(Path.of("datasets/shepp-logan-128.fld"));
        assertArrayEquals(Phantoms.sheppLoganHead(128).values(), head.values());
        Volume ml = VolumeIO.read(Path.of("datasets/marschner-lobb-41.fld"));
        assertArrayEquals(Phantoms.marschnerLobb(41).values(), ml.values());
    }

    private Path avs(String header, byte[] data) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.write(header.getBytes(StandardCharsets.US_ASCII));
        out.write(data);
        Path f = Files.createTempFile(tmp, "bad", ".fld");
        Files.write(f, out.toByteArray());
        return f;
    }

    private static String header(String... lines) {
        return "# AVS field file\n" + String.join("\n", lines) + "\n\f\f";
    }

    /** The lines of {@code base}, then {@code extra} (a later key overrides an earlier one). */
    private static String header(String[] base, String... extra) {
        return header(Stream.concat(Stream.of(base), Stream.of(extra)).toArray(String[]::new));
    }

    private static final String[] GOOD = {"ndim=3", "dim1=2", "dim2=2", "dim3=2", "nspace=3", "veclen=1", "data=byte", "field=uniform"};

    private static String[] with(String key, String line) {
        return Stream.of(GOOD).map(l -> l.startsWith(key + "=") ? line : l).filter(l -> !l.isEmpty()).toArray(String[]::new);
    }

    private String message(Path f) {
        FileFormatException e = assertThrows(FileFormatException.class, () -> VolumeIO.read(f));
        String m = e.getMessage();
        assertTrue(m.startsWith(f.toString() + ": "), "names the file: " + m);
        assertEquals(-1, m.indexOf('\n'), "one line: " + m);
        return m.substring(f.toString().length() + 2);
    }

    @Test
    void goodHeaderReads() throws IOException {
        Volume v = VolumeIO.read(avs(header(GOOD), new byte[] {1, 2, 3, 4, 5, 6, 7, 8}));
        assertEquals(8, v.max());
        assertEquals(5, v.voxel(0, 0, 1));
    }

    @Test
    void notAnAvsFile() throws IOException {
        assertEquals("not an AVS field file (the first line must be '# AVS field file')",
                message(avs("ndim=3\n\f\f", new byte[8])));
    }

    @Test
    void emptyFile() throws IOException {
        assertEquals("empty file", message(avs("", new byte[0])));
    }

    @Test
    void missingDim() throws IOException {
        assertEquals("missing dim2", message(avs(header(with("dim2", "")), new byte[8])));
    }

    @Test
    void nonNumericDim() throws IOException {
        assertEquals("dim1=two is not a whole number", message(avs(header(with("dim1", "dim1=two")), new byte[8])));
    }

    @Test
    void nonPositiveDim() throws IOException {
        assertEquals("dim3=0 must be positive", message(avs(header(with("dim3", "dim3=0")), new byte[8])));
        assertEquals("dim1=-4 must be positive", message(avs(header(with("dim1", "dim1=-4")), new byte[8])));
    }

    @Test
    void dimsWhoseProductOverflows() throws IOException {
        String m = message(avs(header(with("dim1", "dim1=2000000000"), "dim2=2000000000", "dim3=2000000000"), new byte[8]));
        assertTrue(m.startsWith("dims 2000000000 x 2000000000 x 2000000000 give more voxels than a volume can hold"), m);
    }

    @Test
    void dimsTheHeapCannotHoldAreRefusedBeforeAllocating() throws IOException {
        // 1.9e9 voxels fit an array but not the test heap; a sparse file holds the bytes they claim
        Path f = avs(header("ndim=3", "dim1=1300", "dim2=1200", "dim3=1200", "veclen=1", "data=byte"), new byte[0]);
        try (var ch = java.nio.channels.FileChannel.open(f, java.nio.file.StandardOpenOption.WRITE)) {
            ch.write(ByteBuffer.wrap(new byte[] {0}), 1300L * 1200 * 1200 + 200);
        }
        String m = message(f);
        assertTrue(m.startsWith("1300 x 1200 x 1200 voxels needs 7.0 GB but the heap has"), m);
    }

    @Test
    void ndimOtherThanThree() throws IOException {
        assertEquals("ndim=2 is not supported (only 3)", message(avs(header(with("ndim", "ndim=2")), new byte[8])));
    }

    @Test
    void veclenOtherThanOne() throws IOException {
        assertEquals("veclen=3 is not supported (only scalar fields, veclen=1)",
                message(avs(header(with("veclen", "veclen=3")), new byte[8])));
    }

    @Test
    void unknownDataType() throws IOException {
        assertEquals("unknown data type 'complex' (known: byte, short, ushort, int or integer, float, double, and xdr_ of these for"
                + " big-endian data)", message(avs(header(with("data", "data=complex")), new byte[64])));
    }

    /** AVS's own type names: integer and double little-endian, as the course's files are; the xdr_ types big-endian (XDR). */
    @Test
    void avsOwnTypeNamesAndTheXdrTypesInTheirByteOrder() throws IOException {
        float[] want = {1, -2, 3, 40000, 5.5f, 6, -7, 8};
        String[][] cases = {{"integer", "int"}, {"double", "double"}, {"xdr_integer", "int"}, {"xdr_float", "float"}, {"xdr_double", "double"},
            {"xdr_short", "short"}};
        for (String[] c : cases) {
            boolean big = c[0].startsWith("xdr_");
            int bytes = c[1].equals("double") ? 8 : c[1].equals("short") ? 2 : 4;
            java.nio.ByteBuffer b = java.nio.ByteBuffer.allocate(8 * bytes).order(big ? java.nio.ByteOrder.BIG_ENDIAN : java.nio.ByteOrder.LITTLE_ENDIAN);
            float[] expect = want.clone();
            for (int i = 0; i < 8; i++) {
                switch (c[1]) {
                    case "int" -> b.putInt((int) want[i]);
                    case "short" -> {
                        expect[i] = (short) want[i];
                        b.putShort((short) want[i]);
                    }
                    case "float" -> b.putFloat(want[i]);
                    default -> b.putDouble(want[i]);
                }
                if (c[1].equals("int")) {
                    expect[i] = (int) want[i];
                }
            }
            Volume v = VolumeIO.read(avs(header(with("data", "data=" + c[0])), b.array()));
            assertArrayEquals(expect, v.values(), c[0]);
        }
    }

    @Test
    void noFormFeeds() throws IOException {
        String text = "# AVS field file\n" + String.join("\n", GOOD) + "\n";
        String m = message(avs(text, new byte[] {1, 2, 3, 4, 5, 6, 7, 8}));
        assertTrue(m.startsWith("no form feeds (0x0C 0x0C) end the header"), m);
    }

    @Test
    void aSingleFormFeedAtTheEndOfTheFileEndsNoHeader() throws IOException {
        String text = "# AVS field file\n" + String.join("\n", GOOD) + "\n\f";
        String m = message(avs(text, new byte[0]));
        assertTrue(m.startsWith("no form feeds (0x0C 0x0C) end the header"), m);
    }

    @Test
    void aLineWithAnEmptyKeyIsAKeyLikeAnyOther() throws IOException {
        // "=x" has its '=' first: an unknown (empty) key, ignored as unknown keys are
        assertEquals(8, VolumeIO.read(avs(header(GOOD, "=x"), new byte[] {1, 2, 3, 4, 5, 6, 7, 8})).max());
    }

    @Test
    void dimsAtTheIntAndArrayLimitsAreTakenAndOneMoreIsRefused() throws IOException {
        // 2^31 - 1 is a whole int: refused as too many voxels, not as too large a number; 2^31 is too large
        String m = message(avs(header(with("dim1", "dim1=2147483647"), "dim2=1", "dim3=1"), new byte[8]));
        assertTrue(m.startsWith("dims 2147483647 x 1 x 1 give more voxels than a volume can hold (at most 2147483639)"), m);
        assertEquals("dim1=2147483648 is too large", message(avs(header(with("dim1", "dim1=2147483648"), "dim2=1", "dim3=1"), new byte[8])));
        // exactly the array limit of voxels opens (the header only) and is refused on reading for its missing bytes
        Path limit = avs(header(with("dim1", "dim1=2147483639"), "dim2=1", "dim3=1"), new byte[8]);
        Dataset d = AvsReader.open(limit);
        assertEquals(limit, d.file());
        assertArrayEquals(new int[] {2147483639, 1, 1}, d.grid().dims());
        assertEquals("truncated data: 2147483639 x 1 x 1 byte samples need 2147483639 bytes, found 8", message(limit));
        String past = message(avs(header(with("dim1", "dim1=2147483640"), "dim2=1", "dim3=1"), new byte[8]));
        assertTrue(past.startsWith("dims 2147483640 x 1 x 1 give more voxels"), past);
    }

    @Test
    void equalExtentsAlongAnAxisOfMoreThanOneVoxelAreRefused() throws IOException {
        assertEquals("max_ext must exceed min_ext along axis 2 by a finite amount",
                message(avs(header(GOOD, "min_ext=0 1 0", "max_ext=1 1 1"), new byte[8])));
    }

    @Test
    void truncatedDataSaysHowManyBytesWereExpectedAndFound() throws IOException {
        assertEquals("truncated data: 2 x 2 x 2 short samples need 16 bytes, found 5",
                message(avs(header(with("data", "data=short")), new byte[5])));
    }

    @Test
    void extentsGiveSpacingAndOrigin() throws IOException {
        Volume v = VolumeIO.read(avs(header(with("field", "field=uniform"), "min_ext=1 2 3", "max_ext=2 6 3.5"), new byte[8]));
        assertArrayEquals(new double[] {1, 4, 0.5}, v.spacing(), 1e-12);
        assertArrayEquals(new double[] {1, 2, 3}, v.origin(), 1e-12);
    }

    @Test
    void extentsThatOverflowAreRefused() throws IOException {
        assertEquals("max_ext must exceed min_ext along axis 1 by a finite amount",
                message(avs(header(GOOD, "min_ext=-1e308 0 0", "max_ext=1e308 1 1"), new byte[8])));
    }

    @Test
    void unsupportedExtensionAndMissingFile() throws IOException {
        Path txt = Files.writeString(tmp.resolve("notes.txt"), "hello");
        assertEquals("unsupported file type '.txt' (VolVis reads: " + String.join(", ", VolumeIO.EXTENSIONS.stream().map(x -> "." + x).toList()) + ")", message(txt));
        assertEquals("no such file", message(tmp.resolve("absent.fld")));
        // an empty file whose name says nothing is said to be empty, not of an unknown type
        assertEquals("empty file", message(Files.write(tmp.resolve("blank"), new byte[0])));
    }

    @Test
    void littleEndianSamplesOfEachWidth() throws IOException {
        ByteBuffer b = ByteBuffer.allocate(32).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < 8; i++) {
            b.putFloat(i - 3.5f);
        }
        Volume v = VolumeIO.read(avs(header(with("data", "data=float")), b.array()));
        assertEquals(-3.5f, v.min());
        assertEquals(3.5f, v.max());
        ByteBuffer u = ByteBuffer.allocate(16).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < 8; i++) {
            u.putShort((short) (60000 + i));
        }
        Volume us = VolumeIO.read(avs(header(with("data", "data=ushort")), u.array()));
        assertEquals(60007f, us.max());
    }

    @Test
    void mangledFilesGiveOneLineErrorsNeverACrash() throws IOException {
        // a valid file, then thousands of damaged copies: bytes changed in the header, the body cut
        byte[] good = Files.readAllBytes(avs(header(GOOD[0], GOOD[1], GOOD[2], GOOD[3], "dim3=3", GOOD[5], "data=short",
                "min_ext=0 0 0", "max_ext=1 1 2"), new byte[2 * 2 * 2 * 3 * 2]));
        java.util.Random rnd = new java.util.Random(2026);
        String alphabet = "0123456789=-+.eE #\n\f\u0000xyz";
        int failures = 0;
        for (int trial = 0; trial < 3000; trial++) {
            byte[] b = good.clone();
            int edits = 1 + rnd.nextInt(4);
            for (int e = 0; e < edits; e++) {
                int at = rnd.nextInt(Math.min(b.length, 140));
                b[at] = (byte) alphabet.charAt(rnd.nextInt(alphabet.length()));
            }
            if (rnd.nextInt(4) == 0) {
                b = java.util.Arrays.copyOf(b, rnd.nextInt(b.length + 1));
            }
            Path f = tmp.resolve("m" + trial + ".fld");
            Files.write(f, b);
            try {
                Volume v = VolumeIO.read(f);
                assertEquals(v.voxelCount(), v.values().length);
            } catch (FileFormatException e) {
                failures++;
                assertTrue(e.getMessage().startsWith(f + ": "), e.getMessage());
                assertEquals(-1, e.getMessage().indexOf('\n'), e.getMessage());
            }
            Files.delete(f);
        }
        assertTrue(failures > 500, "most damaged files are refused: " + failures);
    }
}
