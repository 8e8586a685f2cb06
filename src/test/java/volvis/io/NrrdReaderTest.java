package volvis.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.zip.GZIPOutputStream;
import org.apache.commons.compress.compressors.bzip2.BZip2CompressorOutputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.TestData;
import volvis.volume.DataType;
import volvis.volume.Grid;
import volvis.volume.MemoryBudget;
import volvis.volume.Volume;

class NrrdReaderTest {
    @TempDir
    Path tmp;

    // ---------------------------------------------------------------------------------------------
    // shared data, against what VTK read

    @Test
    void sharedHeadsqFilesMatchWhatVtkReadAndTheAvsCopy() throws IOException {
        JsonObject expected = TestData.expected();
        Volume avs = AvsReader.read(TestData.dataset("fld/headsq-ct.fld"), LoadProgress.NONE);
        for (String name : List.of("nrrd/headsq.nhdr", "nrrd/headsq-gzip.nrrd")) {
            Path f = TestData.dataset(name);
            JsonObject e = expected.getAsJsonObject(name);
            Dataset d = NrrdReader.open(f);
            assertEquals("nrrd", d.format());
            assertEquals(e.get("format").getAsString(), d.format());
            JsonArray dims = e.getAsJsonArray("dims");
            assertArrayEquals(new int[] {dims.get(0).getAsInt(), dims.get(1).getAsInt(), dims.get(2).getAsInt()}, d.grid().dims(), name);
            for (int a = 0; a < 3; a++) {
                assertEquals(e.getAsJsonArray("spacing").get(a).getAsDouble(), d.grid().spacing()[a], 1e-9, name + " spacing " + a);
                assertEquals(e.getAsJsonArray("origin").get(a).getAsDouble(), d.grid().origin()[a], 1e-9, name + " origin " + a);
            }
            assertArrayEquals(Grid.identity(), d.grid().direction(), 0, name);
            Map.Entry<String, com.google.gson.JsonElement> field = e.getAsJsonObject("fields").entrySet().iterator().next();
            JsonObject fe = field.getValue().getAsJsonObject();
            assertEquals(1, d.fields().size(), name);
            assertEquals(field.getKey(), d.fields().get(0).name(), name);
            assertEquals(fe.get("components").getAsInt(), d.fields().get(0).components(), name);
            assertEquals(1, d.steps());
            Volume v = d.read(field.getKey(), 0, LoadProgress.NONE);
            assertEquals(fe.get("type").getAsString(), v.type().cName(), name);
            assertEquals(fe.get("min").getAsDouble(), v.min(), 1e-6, name + " min");
            assertEquals(fe.get("max").getAsDouble(), v.max(), 1e-6, name + " max");
            double sum = 0;
            long nonzero = 0;
            for (float x : v.values()) {
                sum += x;
                nonzero += x != 0 ? 1 : 0;
            }
            assertEquals(fe.get("mean").getAsDouble(), sum / v.voxelCount(), 1e-5 * fe.get("mean").getAsDouble(), name + " mean");
            assertEquals(fe.get("nonzero_fraction").getAsDouble(), nonzero / (double) v.voxelCount(), 1e-5, name + " nonzero");
            assertArrayEquals(avs.values(), v.values(), name + " against fld/headsq-ct.fld");
        }
    }

    // ---------------------------------------------------------------------------------------------
    // encodings, skips, byte order

    @Test
    void readsBzip2AttachedData() throws IOException {
        float[] v = ramp(24, -5);
        Path f = attached("b.nrrd", header("short", "bzip2", "little", "2 3 4"), bzip2(samples(DataType.SHORT, ByteOrder.LITTLE_ENDIAN, v)));
        Dataset d = NrrdReader.open(f);
        assertEquals("ImageScalars", d.defaultField());
        Volume vol = d.readDefault(LoadProgress.NONE);
        assertArrayEquals(v, vol.values());
        assertEquals(DataType.SHORT, vol.type());
        assertArrayEquals(new int[] {2, 3, 4}, vol.dims());
    }

    @Test
    void byteSkipMinusOneTakesTheLastBytesAndLineSkipSkipsLines() throws IOException {
        float[] v = ramp(8, 1);
        byte[] data = samples(DataType.USHORT, ByteOrder.BIG_ENDIAN, v);
        // junk of a length the header does not state, before the data
        Files.write(tmp.resolve("tail.raw"), concat("some preamble of any length\u0001\u0002".getBytes(StandardCharsets.ISO_8859_1), data));
        Path h1 = text("tail.nhdr", header("ushort", "raw", "big", "2 2 2") + "byte skip: -1\ndata file: tail.raw\n");
        assertArrayEquals(v, NrrdReader.open(h1).readDefault(LoadProgress.NONE).values());

        Files.write(tmp.resolve("lines.raw"), concat("P5\n# two text lines\n".getBytes(StandardCharsets.ISO_8859_1), data));
        Path h2 = text("lines.nhdr", header("ushort", "raw", "big", "2 2 2") + "line skip: 2\ndata file: ./lines.raw\n");
        assertArrayEquals(v, NrrdReader.open(h2).readDefault(LoadProgress.NONE).values());

        // attached raw: byte skip -1 also counts from the end, after whatever follows the header
        Path h3 = attached("a.nrrd", header("ushort", "raw", "big", "2 2 2") + "byte skip: -1\n", concat(new byte[] {9, 9, 9}, data));
        assertArrayEquals(v, NrrdReader.open(h3).readDefault(LoadProgress.NONE).values());
    }

    @Test
    void compressedDataSkipLinesBeforeAndBytesAfterDecompressing() throws IOException {
        float[] v = ramp(8, 3);
        byte[] decoded = concat(new byte[] {7, 7, 7, 7, 7}, samples(DataType.INT, ByteOrder.LITTLE_ENDIAN, v));
        Files.write(tmp.resolve("skip.gz"), concat("line one\nline two\n".getBytes(StandardCharsets.ISO_8859_1), gzip(decoded)));
        Path g = text("g.nhdr", header("int", "gz", "little", "2 2 2") + "line skip: 2\nbyte skip: 5\ndata file: skip.gz\n");
        assertArrayEquals(v, NrrdReader.open(g).readDefault(LoadProgress.NONE).values());

        Files.write(tmp.resolve("skip.bz2"), concat("x\n".getBytes(StandardCharsets.ISO_8859_1), bzip2(decoded)));
        Path b = text("b.nhdr", header("int", "bz2", "little", "2 2 2") + "lineskip: 1\nbyteskip: 5\ndatafile: skip.bz2\n");
        assertArrayEquals(v, NrrdReader.open(b).readDefault(LoadProgress.NONE).values());
    }

    @Test
    void readsAsciiAndHex() throws IOException {
        Path a = attached("a.nrrd", header("float", "ascii", null, "2 2 2"),
                "1.5 -2\n3e2,\t4\n  nan 0.25\n-7 8\n".getBytes(StandardCharsets.ISO_8859_1));
        Volume va = NrrdReader.open(a).readDefault(LoadProgress.NONE);
        // the NaN is replaced by the minimum, as every Volume does
        assertArrayEquals(new float[] {1.5f, -2, 300, 4, -7, 0.25f, -7, 8}, va.values());

        Path t = attached("t.nrrd", header("uint8", "text", null, "2 2 2") + "line skip: 1\n",
                "skipped line 99 99\n0 1 2 3 4 5 6 255".getBytes(StandardCharsets.ISO_8859_1));
        assertArrayEquals(new float[] {0, 1, 2, 3, 4, 5, 6, 255}, NrrdReader.open(t).readDefault(LoadProgress.NONE).values());

        Path h = attached("h.nrrd", header("short", "hex", "big", "2 2 2"),
                "0001 FFFF\n00 02 7fff\n8000 0003\n0004 0005".getBytes(StandardCharsets.ISO_8859_1));
        assertArrayEquals(new float[] {1, -1, 2, 32767, -32768, 3, 4, 5}, NrrdReader.open(h).readDefault(LoadProgress.NONE).values());
    }

    @Test
    void bigEndianShortFloatAndDouble() throws IOException {
        float[] v = {-1.5f, 2.25f, 1e6f, -3, 0, 7.125f, -1e-3f, 42};
        for (DataType t : List.of(DataType.SHORT, DataType.FLOAT, DataType.DOUBLE)) {
            float[] want = t == DataType.SHORT ? new float[] {-1, 2, 30000, -3, 0, 7, -300, 42} : v;
            Path f = attached("be-" + t.label() + ".nrrd", header(t.cName(), "raw", "big", "2 2 2"), samples(t, ByteOrder.BIG_ENDIAN, want));
            Volume vol = NrrdReader.open(f).readDefault(LoadProgress.NONE);
            assertEquals(t, vol.type());
            assertArrayEquals(want, vol.values(), t.label());
        }
    }

    @Test
    void everyTypeNameOfTheSpecDecodesAsItsType() throws IOException {
        Map<DataType, List<String>> names = Map.of(
                DataType.CHAR, List.of("signed char", "int8", "int8_t"),
                DataType.BYTE, List.of("uchar", "unsigned char", "uint8", "uint8_t"),
                DataType.SHORT, List.of("short", "short int", "signed short", "signed short int", "int16", "int16_t"),
                DataType.USHORT, List.of("ushort", "unsigned short", "unsigned short int", "uint16", "uint16_t"),
                DataType.INT, List.of("int", "signed int", "int32", "int32_t"),
                DataType.UINT, List.of("uint", "unsigned int", "uint32", "uint32_t"),
                DataType.LONG, List.of("longlong", "long long", "long long int", "signed long long", "signed long long int", "int64", "int64_t"),
                DataType.ULONG, List.of("ulonglong", "unsigned long long", "unsigned long long int", "uint64", "uint64_t"),
                DataType.FLOAT, List.of("float"),
                DataType.DOUBLE, List.of("double"));
        Map<String, DataType> all = new HashMap<>();
        names.forEach((t, ns) -> ns.forEach(n -> all.put(n, t)));
        assertEquals(all, NrrdReader.typeNames(), "the reader knows exactly the spec's names");
        for (Map.Entry<String, DataType> e : all.entrySet()) {
            DataType t = e.getValue();
            // the all-ones pattern in the last sample tells signed from unsigned and the width
            byte[] data = new byte[8 * t.bytesPerSample()];
            ByteBuffer b = ByteBuffer.wrap(data).order(ByteOrder.LITTLE_ENDIAN);
            for (int i = 0; i < 7; i++) {
                put(b, t, i + 1);
            }
            for (int k = 0; k < t.bytesPerSample(); k++) {
                b.put((byte) (t.isIntegral() ? 0xFF : 0));
            }
            float last = !t.isIntegral() ? 0 : switch (t) {
                case CHAR, SHORT, INT, LONG -> -1;
                case BYTE -> 255;
                case USHORT -> 65535;
                case UINT -> (float) 4294967295L;
                default -> 0x1p64f; // 2^64 − 1 rounds to 2^64 in float
            };
            Path f = attached("t.nrrd", header(e.getKey().toUpperCase(java.util.Locale.ROOT), "raw", "little", "2 2 2"), data);
            Volume v = NrrdReader.open(f).readDefault(LoadProgress.NONE);
            assertEquals(t, v.type(), e.getKey());
            assertArrayEquals(new float[] {1, 2, 3, 4, 5, 6, 7, last}, v.values(), e.getKey());
        }
    }

    @Test
    void fieldIsNamedByContent() throws IOException {
        Path f = attached("c.nrrd", header("uchar", "raw", null, "2 2 2") + "content: bonsai tree\n", new byte[8]);
        assertEquals(List.of("bonsai tree"), NrrdReader.open(f).fields().stream().map(FieldInfo::name).toList());
    }

    // ---------------------------------------------------------------------------------------------
    // several data files

    @Test
    void listOfSliceFilesAndFormatPattern() throws IOException {
        float[] v = ramp(2 * 2 * 3, 10);
        for (int z = 0; z < 3; z++) {
            byte[] slice = samples(DataType.SHORT, ByteOrder.LITTLE_ENDIAN, java.util.Arrays.copyOfRange(v, 4 * z, 4 * z + 4));
            Files.createDirectories(tmp.resolve("sub"));
            Files.write(tmp.resolve("sub/slice" + String.format("%03d", 2 * z + 1) + ".raw"), slice);
            Files.write(tmp.resolve("l" + z + ".raw"), slice);
        }
        Path list = text("list.nhdr", header("short", "raw", "little", "2 2 3") + "data file: LIST\nl0.raw\nl1.raw\n" + tmp.resolve("l2.raw") + "\n");
        assertArrayEquals(v, NrrdReader.open(list).readDefault(LoadProgress.NONE).values());
        Path pattern = text("pattern.nhdr", header("short", "raw", "little", "2 2 3") + "data file: sub/slice%03d.raw 1 5 2\n");
        assertArrayEquals(v, NrrdReader.open(pattern).readDefault(LoadProgress.NONE).values());
        Path down = text("down.nhdr", header("short", "raw", "little", "2 2 3") + "data file: sub/slice%03d.raw 5 1 -2 2\n");
        float[] reversed = new float[12];
        for (int z = 0; z < 3; z++) {
            System.arraycopy(v, 4 * (2 - z), reversed, 4 * z, 4);
        }
        assertArrayEquals(reversed, NrrdReader.open(down).readDefault(LoadProgress.NONE).values());
    }

    @Test
    void aPatternNamingOneFileReadsIt() throws IOException {
        float[] v = ramp(8, 3);
        Files.write(tmp.resolve("only7.raw"), samples(DataType.SHORT, ByteOrder.LITTLE_ENDIAN, v));
        Path f = text("one.nhdr", header("short", "raw", "little", "2 2 2") + "data file: only%d.raw 7 7 1 3\n");
        assertArrayEquals(v, NrrdReader.open(f).readDefault(LoadProgress.NONE).values());
    }

    @Test
    void spaceDirectionsWithoutASpaceAreThreeDimensional() throws IOException {
        Path f = attached("dirs.nrrd", header("uchar", "raw", null, "2 2 2")
                + "space directions: (2,0,0) (0,3,0) (0,0,4)\nspace origin: (1,2,3)\n", new byte[8]);
        Dataset d = NrrdReader.open(f);
        assertArrayEquals(new double[] {2, 3, 4}, d.grid().spacing(), 0);
        assertArrayEquals(new double[] {1, 2, 3}, d.grid().origin(), 0);
        Path g = attached("dim3.nrrd", header("uchar", "raw", null, "2 2 2") + "space dimension: 3\n"
                + "space directions: (0,2,0) (3,0,0) (0,0,4)\n", new byte[8]);
        assertArrayEquals(new double[] {2, 3, 4}, NrrdReader.open(g).grid().spacing(), 0);
    }

    @Test
    void listOfGzipVolumesOneFilePerTimeStep() throws IOException {
        // subdimension 3: each file holds a whole volume, the 4th axis is time
        for (int t = 0; t < 3; t++) {
            Files.write(tmp.resolve("t" + t + ".gz"), gzip(samples(DataType.FLOAT, ByteOrder.LITTLE_ENDIAN, ramp(8, 100 * t))));
        }
        Path f = text("series.nhdr", header("float", "gzip", "little", "2 2 2 3", 4) + "kinds: domain domain domain time\n"
                + "data file: LIST 3\nt0.gz\nt1.gz\nt2.gz\n");
        Dataset d = NrrdReader.open(f);
        assertEquals(3, d.steps());
        assertArrayEquals(ramp(8, 200), d.read("ImageFile", 2, LoadProgress.NONE).values());
    }

    // ---------------------------------------------------------------------------------------------
    // 4D

    @Test
    void vectorsOnTheFirstAxisGiveComponentsAndMagnitude() throws IOException {
        float[] v = new float[3 * 8];
        for (int i = 0; i < 8; i++) {
            v[3 * i] = i;
            v[3 * i + 1] = -2 * i;
            v[3 * i + 2] = 2;
        }
        Path f = attached("vec.nrrd", header("float", "raw", "little", "3 2 2 2", 4) + "content: flow\nkinds: 3-vector domain domain domain\n"
                + "spacings: nan 0.5 0.5 2\n", samples(DataType.FLOAT, ByteOrder.LITTLE_ENDIAN, v));
        Dataset d = NrrdReader.open(f);
        assertEquals(List.of("flow:0", "flow:1", "flow:2", "flow:magnitude"), d.fields().stream().map(FieldInfo::name).toList());
        assertArrayEquals(new int[] {2, 2, 2}, d.grid().dims());
        assertArrayEquals(new double[] {0.5, 0.5, 2}, d.grid().spacing(), 0);
        assertEquals(1, d.steps());
        Volume c1 = d.read("flow:1", 0, LoadProgress.NONE);
        assertEquals("flow:1", c1.name());
        for (int i = 0; i < 8; i++) {
            assertEquals(-2 * i, c1.values()[i], 0);
        }
        Volume m = d.read("flow:magnitude", 0, LoadProgress.NONE);
        assertEquals(DataType.FLOAT, m.type());
        for (int i = 0; i < 8; i++) {
            assertEquals(Math.sqrt(5.0 * i * i + 4), m.values()[i], 1e-5);
        }
    }

    @Test
    void noneSpaceDirectionMarksTheComponentAxisAndAListOnTheLastAxisIsComponentsToo() throws IOException {
        byte[] first = samples(DataType.SHORT, ByteOrder.LITTLE_ENDIAN, new float[] {3, 4, 6, 8, 0, 0, 1, 0, -3, 4, 9, 12, 5, 0, 0, 5});
        Path a = attached("none.nrrd", header("short", "raw", "little", "2 2 2 2", 4) + "space: RAS\n"
                + "space directions: none (1,0,0) (0,1,0) (0,0,1)\n", first);
        Dataset da = NrrdReader.open(a);
        assertEquals(3, da.fields().size());
        assertArrayEquals(new float[] {5, 10, 0, 1, 5, 15, 5, 5}, da.read("ImageScalars:magnitude", 0, LoadProgress.NONE).values(), 1e-6f);
        assertArrayEquals(new float[] {4, 8, 0, 0, 4, 12, 0, 5}, da.read("ImageScalars:1", 0, LoadProgress.NONE).values());

        // the same numbers with the two-component axis last: each component a whole volume
        float[] c0 = {3, 6, 0, 1, -3, 9, 5, 0};
        float[] c1 = {4, 8, 0, 0, 4, 12, 0, 5};
        float[] last = concatFloats(c0, c1);
        Path b = attached("last.nrrd", header("short", "gzip", "little", "2 2 2 2", 4) + "kinds: space space space list\n",
                gzip(samples(DataType.SHORT, ByteOrder.LITTLE_ENDIAN, last)));
        Dataset db = NrrdReader.open(b);
        assertEquals(1, db.steps());
        assertArrayEquals(c0, db.read("ImageScalars:0", 0, LoadProgress.NONE).values());
        assertArrayEquals(c1, db.read("ImageScalars:1", 0, LoadProgress.NONE).values());
        assertArrayEquals(new float[] {5, 10, 0, 1, 5, 15, 5, 5}, db.read("ImageScalars:magnitude", 0, LoadProgress.NONE).values(), 1e-6f);
    }

    @Test
    void theMagnitudeOfWholeVolumeComponentsAsksRoomForTwoVolumesBeforeAllocating() throws IOException {
        // the sum of squares and one component block at a time: 8 bytes a voxel. A fifth of the free heap in
        // voxels fits one float volume (4 bytes a voxel) but not the two
        System.gc();
        long n = Math.min(MemoryBudget.available() / 5, Integer.MAX_VALUE - 8L);
        Path f = attached("two-volumes.nrrd", header("float", "gzip", "little", n + " 1 1 2", 4)
                + "kinds: space space space list\n", gzip(new byte[16]));
        FileFormatException e = assertThrows(FileFormatException.class,
                () -> NrrdReader.open(f).read("ImageScalars:magnitude", 0, LoadProgress.NONE));
        assertMessage(e, f, n + " x 1 x 1 voxels needs " + MemoryBudget.formatBytes(8 * n) + " but the heap has ");
    }

    @Test
    void timeAxisGivesStepsAndReadsOnlyTheStepAsked() throws IOException {
        float[] all = new float[8 * 4];
        for (int i = 0; i < all.length; i++) {
            all[i] = i;
        }
        byte[] data = samples(DataType.USHORT, ByteOrder.LITTLE_ENDIAN, all);
        // the gzip stream holds only three of the four steps: step 2 reads, step 3 is truncated
        byte[] threeSteps = gzip(java.util.Arrays.copyOf(data, 3 * 16));
        Path f = attached("time.nrrd", header("ushort", "gzip", "little", "2 2 2 4", 4) + "kinds: space space space time\n"
                + "axis mins: 0 0 0 10\nspacings: 1 1 1 0.5\n", threeSteps);
        Dataset d = NrrdReader.open(f);
        assertEquals(List.of("ImageScalars"), d.fields().stream().map(FieldInfo::name).toList());
        assertArrayEquals(new double[] {10, 10.5, 11, 11.5}, d.times(), 1e-12);
        assertArrayEquals(java.util.Arrays.copyOfRange(all, 16, 24), d.read("ImageScalars", 2, LoadProgress.NONE).values());
        FileFormatException e = assertThrows(FileFormatException.class, () -> d.read("ImageScalars", 3, LoadProgress.NONE));
        assertMessage(e, f, "truncated");

        // a last axis that space directions mark 'none' and no kind names: time steps, indexed
        Path g = attached("time2.nrrd", header("ushort", "raw", "little", "2 2 2 4", 4)
                + "space dimension: 3\nspace directions: (2,0,0) (0,2,0) (0,0,2) none\n", data);
        Dataset dg = NrrdReader.open(g);
        assertArrayEquals(new double[] {0, 1, 2, 3}, dg.times(), 0);
        assertArrayEquals(java.util.Arrays.copyOfRange(all, 24, 32), dg.read("ImageScalars", 3, LoadProgress.NONE).values());
        assertArrayEquals(new double[] {2, 2, 2}, dg.grid().spacing(), 0);

        // times from the axis's min and max when it has no spacing; a max alone gives steps from 0; a bad spacing is refused
        Path mm = attached("time4.nrrd", header("ushort", "raw", "little", "2 2 2 4", 4) + "kinds: space space space time\n"
                + "axis mins: 0 0 0 2\naxis maxs: 1 1 1 8\n", data);
        assertArrayEquals(new double[] {2, 4, 6, 8}, NrrdReader.open(mm).times(), 1e-12);
        Path maxOnly = attached("time5.nrrd", header("ushort", "raw", "little", "2 2 2 4", 4) + "kinds: space space space time\n"
                + "axis maxs: 1 1 1 8\n", data);
        assertArrayEquals(new double[] {0, 1, 2, 3}, NrrdReader.open(maxOnly).times(), 1e-12);
        Path one = attached("time6.nrrd", header("ushort", "raw", "little", "2 2 2 1", 4) + "kinds: space space space time\n"
                + "axis mins: 0 0 0 5\naxis maxs: 1 1 1 5\n", java.util.Arrays.copyOf(data, 16));
        assertArrayEquals(new double[] {5}, NrrdReader.open(one).times(), 1e-12);
        Path backwards = attached("time7.nrrd", header("ushort", "raw", "little", "2 2 2 4", 4) + "kinds: space space space time\n"
                + "axis mins: 0 0 0 8\naxis maxs: 1 1 1 2\n", data);
        assertMessage(assertThrows(FileFormatException.class, () -> NrrdReader.open(backwards)), backwards,
                "the time axis (axis 4) must have a positive spacing, not -2");
        Path zero = attached("time8.nrrd", header("ushort", "raw", "little", "2 2 2 4", 4) + "kinds: space space space time\n"
                + "spacings: 1 1 1 0\n", data);
        assertMessage(assertThrows(FileFormatException.class, () -> NrrdReader.open(zero)), zero, "must have a positive spacing, not 0");

        // time on the first axis: each voxel's samples over time are interleaved
        Path h = attached("time3.nrrd", header("ushort", "raw", "little", "4 2 2 2", 4) + "kinds: time space space space\n", data);
        Dataset dh = NrrdReader.open(h);
        assertEquals(4, dh.steps());
        assertEquals(1, dh.fields().size());
        float[] s1 = dh.read("ImageScalars", 1, LoadProgress.NONE).values();
        for (int i = 0; i < 8; i++) {
            assertEquals(4 * i + 1, s1[i], 0);
        }
    }

    // ---------------------------------------------------------------------------------------------
    // geometry

    @Test
    void spaceDirectionsThatFlipAndPermuteAxes() throws IOException {
        Path f = attached("dir.nrrd", header("uchar", "raw", null, "2 3 4") + "space: left-posterior-superior\n"
                + "space directions: (0,2,0) (-3,0,0) (0, 0, -1.5)\nspace origin: (10,20,30)\n", new byte[24]);
        Grid g = NrrdReader.open(f).grid();
        assertArrayEquals(new int[] {2, 3, 4}, g.dims());
        assertArrayEquals(new double[] {2, 3, 1.5}, g.spacing(), 1e-12);
        assertArrayEquals(new double[] {10, 20, 30}, g.origin(), 0);
        assertArrayEquals(new double[] {0, -1, 0, 1, 0, 0, 0, 0, -1}, g.direction(), 1e-12);
        assertArrayEquals(new double[] {10 - 3 * 2, 20 + 2 * 1, 30 - 1.5 * 3}, g.worldFromVoxel(1, 2, 3), 1e-12);
    }

    @Test
    void spacingsAndAxisMinsWithoutSpace() throws IOException {
        Path f = attached("sp.nrrd", header("uchar", "raw", null, "2 3 4") + "spacings: 0.5 NaN -2\naxis mins: 1 2 3\n", new byte[24]);
        Grid g = NrrdReader.open(f).grid();
        assertArrayEquals(new double[] {0.5, 1, 2}, g.spacing(), 0);
        // teem's default centring is cell: the first sample half a spacing in from the min (-1 for the turned axis);
        // the axis without a spacing has no cell to centre in, and starts at its min
        assertArrayEquals(new double[] {1.25, 2, 3 - 1}, g.origin(), 0);
        assertArrayEquals(new double[] {1.25, 2 + 1, 2 - 2 * 2}, g.worldFromVoxel(0, 1, 2), 1e-12);
        // node-centred axes start at their mins
        Path n = attached("nodes.nrrd", header("uchar", "raw", null, "2 3 4") + "spacings: 0.5 NaN -2\naxis mins: 1 2 3\n"
                + "centers: node cell node\n", new byte[24]);
        assertArrayEquals(new double[] {1, 2, 3}, NrrdReader.open(n).grid().origin(), 0);
    }

    @Test
    void axisMinsAndMaxsWithoutSpacingsGiveTheSpacingAsTeemDoes() throws IOException {
        // axis 1 cell-centred by default: 2 cells over [0, 4], samples at 1 and 3; axis 2 node-centred: 3 nodes over
        // [10, 16]; axis 3 has its own spacing, which the span does not override, and its cell's centre half of it in
        Path f = attached("span.nrrd", header("uchar", "raw", null, "2 3 4") + "axis mins: 0 10 5\naxis maxs: 4 16 100\n"
                + "centers: ??? node cell\nspacings: nan nan 0.5\n", new byte[24]);
        Grid g = NrrdReader.open(f).grid();
        assertArrayEquals(new double[] {2, 3, 0.5}, g.spacing(), 1e-12);
        assertArrayEquals(new double[] {1, 10, 5.25}, g.origin(), 1e-12);
        assertArrayEquals(new double[] {3, 16, 6.75}, g.worldFromVoxel(1, 2, 3), 1e-12);
        // a span from high to low turns the axis; a min equal to the max says nothing (spacing 1 from the min)
        Path cell = attached("cells.nrrd", header("uchar", "raw", null, "2 2 4") + "axis mins: 0 0 7\naxis maxs: -4 1 7\n"
                + "centerings: cell cell cell\n", new byte[16]);
        Grid c = NrrdReader.open(cell).grid();
        assertArrayEquals(new double[] {-1, 0.25, 7}, c.worldFromVoxel(0, 0, 0), 1e-12);
        assertArrayEquals(new double[] {-3, 0.75, 10}, c.worldFromVoxel(1, 1, 3), 1e-12);
        // spacings that say it all: the spans are not read, so a file with odd ones opens as it did before they were
        Path odd = attached("odd.nrrd", header("uchar", "raw", null, "2 2 2") + "spacings: 2 2 2\naxis maxs: 0 0\ncenters: cell\n",
                new byte[8]);
        assertArrayEquals(new double[] {2, 2, 2}, NrrdReader.open(odd).grid().spacing(), 0);
    }

    // ---------------------------------------------------------------------------------------------
    // faults

    @Test
    void magic() {
        assertTrue(NrrdReader.looksLikeNrrd("NRRD0004\n".getBytes(StandardCharsets.ISO_8859_1)));
        assertTrue(NrrdReader.looksLikeNrrd("NRRD0001".getBytes(StandardCharsets.ISO_8859_1)));
        assertFalse(NrrdReader.looksLikeNrrd("NRRD000".getBytes(StandardCharsets.ISO_8859_1)));
        assertFalse(NrrdReader.looksLikeNrrd("NRRD00x4".getBytes(StandardCharsets.ISO_8859_1)));
        assertFalse(NrrdReader.looksLikeNrrd("# AVS field file".getBytes(StandardCharsets.ISO_8859_1)));
    }

    @Test
    void theMagicsVersionsOneToFiveAreReadAndNoOthers() throws IOException {
        String fields = "dimension: 3\ntype: uchar\nsizes: 2 2 2\nencoding: raw\n\n";
        byte[] data = {1, 2, 3, 4, 5, 6, 7, 8};
        for (char v = '1'; v <= '5'; v++) {
            Path f = tmp.resolve("v" + v + ".nrrd");
            Files.write(f, concat(("NRRD000" + v + "\n" + fields).getBytes(StandardCharsets.ISO_8859_1), data));
            assertEquals(8f, NrrdReader.open(f).readDefault(LoadProgress.NONE).max(), "version " + v);
            // CR LF line ends as well
            Path crlf = tmp.resolve("crlf" + v + ".nrrd");
            Files.write(crlf, concat(("NRRD000" + v + "\r\n" + fields.replace("\n", "\r\n")).getBytes(StandardCharsets.ISO_8859_1), data));
            assertEquals(8f, NrrdReader.open(crlf).readDefault(LoadProgress.NONE).max(), "version " + v + " with CR LF");
        }
        faultRaw("NRRD0000\n" + fields, "is not a NRRD version this reader knows");
        faultRaw("NRRD0006\n" + fields, "is not a NRRD version this reader knows");
        faultRaw("NRRD00044\n" + fields, "not a NRRD file");
        faultRaw("NRRD000", "not a NRRD file");
        faultRaw("NRRD", "not a NRRD file");
    }

    @Test
    void headerFaultsAreOneLineMessagesNamingTheFile() throws IOException {
        String ok = "dimension: 3\ntype: uchar\nsizes: 2 2 2\nencoding: raw\n";
        faultAttached("# AVS field file\n", "not a NRRD file");
        faultRaw("NRRD0009\n" + ok + "\n", "NRRD0009");
        faultAttached(ok.replace("sizes: 2 2 2\n", ""), "missing sizes");
        faultAttached(ok.replace("type: uchar\n", ""), "missing type");
        faultAttached(ok.replace("encoding: raw\n", ""), "missing encoding");
        faultAttached(ok.replace("dimension: 3\n", ""), "missing dimension");
        faultAttached(ok.replace("uchar", "complex64"), "unknown type 'complex64'");
        faultAttached(ok.replace("uchar", "block") + "block size: 4\n", "type block is not supported");
        faultAttached(ok.replace("raw", "zstd"), "unknown encoding 'zstd'");
        faultAttached(ok.replace("uchar", "short"), "missing endian");
        faultAttached(ok.replace("sizes: 2 2 2", "sizes: 2 2"), "has 2 numbers");
        faultAttached(ok.replace("sizes: 2 2 2", "sizes: 2 0 2"), "sizes 0 is out of range");
        faultAttached(ok.replace("sizes: 2 2 2", "sizes: 100000 100000 100000"), "more voxels than a volume can hold");
        faultAttached(ok.replace("sizes: 2 2 2", "sizes: 4611686018427387904 4611686018427387904 4"), "more voxels than a volume can hold");
        faultAttached(ok.replace("dimension: 3", "dimension: 1").replace("sizes: 2 2 2", "sizes: 8"), "dimension 1 is not supported");
        faultAttached(ok.replace("dimension: 3", "dimension: 5").replace("sizes: 2 2 2", "sizes: 2 2 2 2 2"), "dimension 5 is not supported");
        faultAttached(ok.replace("dimension: 3", "dimension: 4").replace("sizes: 2 2 2", "sizes: 2 2 2 2")
                + "kinds: space list space space\n", "axis 2 is not spatial");
        faultAttached(ok.replace("dimension: 3", "dimension: 4").replace("sizes: 2 2 2", "sizes: 2 2 2 2")
                + "kinds: vector space space time\n", "both non-spatial");
        faultAttached(ok + "kinds: RGB-color space space\n", "2D image");
        faultAttached(ok + "space: RAS\nspace directions: (1,0,0) (0,1,0)\n", "space directions has 2 entries");
        faultAttached(ok + "space: RAS\nspace directions: (1,0,0) (0,1,0) (0,0)\n", "needs 3 numbers");
        faultAttached(ok + "space: RAS\nspace directions: (1,0,0) (2,0,0) (0,0,1)\n", "singular");
        faultAttached(ok + "space: RAST\n", "space dimension 4 is not supported");
        faultAttached(ok + "space: up-down-sideways\n", "unknown space");
        faultAttached(ok + "byte skip: -2\n", "byte skip -2 is out of range");
        faultAttached(ok.replace("raw", "gzip") + "byte skip: -1\n", "byte skip -1 is only defined for raw");
        faultAttached(ok + "this line has no colon\n", "neither 'field: value' nor 'key:=value'");
        // header lines are counted from the magic, as an editor numbers them
        faultAttached(ok + "this line has no colon\n", "header line 6 is neither");
        faultAttached(ok.replace("dimension: 3", "dimension: 4").replace("sizes: 2 2 2", "sizes: 2 2 2 2")
                + "kinds: vector space space time\n", "axes 1 and 4 are both non-spatial");
        faultAttached(ok + "kinds: space space list\n", "axis 3 is not spatial");
        faultAttached(ok + "space dimension: 4\n", "space dimension 4 is not supported");
        faultAttached(ok + "space: RAS\nspace dimension: 4\n", "space 'RAS' and space dimension 4 disagree");
        faultAttached(ok + "sizes: 3 3 3\n", "given twice");
        faultRaw("NRRD0004\n" + ok, "no data");
    }

    @Test
    void keyValuePairsAndCommentsAreIgnored() throws IOException {
        Path f = attached("kv.nrrd", "# a comment\ndimension: 3\nmy key:=value: with colons\ntype: uchar\nsizes: 2 2 2\n"
                + "# sizes: 9 9 9\nencoding: raw\nunknown field: whatever\n", new byte[] {1, 2, 3, 4, 5, 6, 7, 8});
        assertArrayEquals(new float[] {1, 2, 3, 4, 5, 6, 7, 8}, NrrdReader.open(f).readDefault(LoadProgress.NONE).values());
    }

    @Test
    void headerWithWindowsLineEnds() throws IOException {
        Path f = tmp.resolve("crlf.nrrd");
        String h = "NRRD0004\r\ntype: int8\r\ndimension: 3\r\nsizes: 2 2 1\r\nencoding: raw\r\ncontent: crlf\r\n\r\n";
        Files.write(f, concat(h.getBytes(StandardCharsets.ISO_8859_1), new byte[] {-1, 2, -3, 4}));
        Dataset d = NrrdReader.open(f);
        assertEquals("crlf", d.defaultField());
        assertArrayEquals(new float[] {-1, 2, -3, 4}, d.readDefault(LoadProgress.NONE).values());
    }

    @Test
    void headerWithoutEndIsRefusedWithinItsBound() throws IOException {
        StringBuilder sb = new StringBuilder("NRRD0004\n");
        while (sb.length() < NrrdReader.MAX_HEADER_BYTES + 100) {
            sb.append("# a comment line that goes on and on\n");
        }
        faultRaw(sb.toString(), "no blank line ends the header");
    }

    @Test
    void dataFaultsAreFoundAndNamed() throws IOException {
        String h = "NRRD0005\ndimension: 3\ntype: short\nendian: little\nsizes: 4 4 4\n";
        // raw too short: found from the size at open, before anything is allocated
        Path shortRaw = attached("short.nrrd", h.substring(9) + "encoding: raw\n", new byte[100]);
        assertMessage(assertThrows(FileFormatException.class, () -> NrrdReader.open(shortRaw)), shortRaw, "expected 128 bytes, found 100");
        Files.write(tmp.resolve("short.raw"), new byte[127]);
        Path shortDetached = text("short.nhdr", h + "encoding: raw\nbyte skip: 1\ndata file: short.raw\n");
        assertMessage(assertThrows(FileFormatException.class, () -> NrrdReader.open(shortDetached)), shortDetached,
                "truncated data in short.raw: expected 128 bytes, found 126");

        Path missing = text("missing.nhdr", h + "encoding: raw\ndata file: nowhere.raw\n");
        assertMessage(assertThrows(FileFormatException.class, () -> NrrdReader.open(missing)), missing, "data file 'nowhere.raw' not found");
        Path missingInList = text("missing-list.nhdr", h + "encoding: raw\ndata file: LIST\nshort.raw\n");
        assertMessage(assertThrows(FileFormatException.class, () -> NrrdReader.open(missingInList)), missingInList, "names 1 file");
        Path badPattern = text("pattern.nhdr", h + "encoding: raw\ndata file: s%03d.raw 0 3 0\n");
        assertMessage(assertThrows(FileFormatException.class, () -> NrrdReader.open(badPattern)), badPattern, "step 0");

        // compressed data too short: found when read, with the numbers
        Path shortGz = attached("short-gz.nrrd", h.substring(9) + "encoding: gzip\n", gzip(new byte[100]));
        Dataset d = NrrdReader.open(shortGz);
        assertMessage(assertThrows(FileFormatException.class, () -> d.readDefault(LoadProgress.NONE)), shortGz,
                "truncated data: expected 128 bytes, found 100");

        byte[] gz = gzip(new byte[128]);
        byte[] cut = java.util.Arrays.copyOf(gz, gz.length / 2);
        Path cutGz = attached("cut.nrrd", h.substring(9) + "encoding: gzip\n", cut);
        // the attached data's own file is named once, and no Java class name reaches the user
        FileFormatException cutFault = assertThrows(FileFormatException.class, () -> NrrdReader.open(cutGz).readDefault(LoadProgress.NONE));
        assertMessage(cutFault, cutGz, "corrupt gzip data: ");
        assertEquals(cutFault.getMessage().indexOf("cut.nrrd"), cutFault.getMessage().lastIndexOf("cut.nrrd"), cutFault.getMessage());
        assertFalse(cutFault.getMessage().contains("Exception"), cutFault.getMessage());
        byte[] flipped = gz.clone();
        for (int i = 10; i < flipped.length - 8; i++) {
            flipped[i] ^= 0x5A;
        }
        Path badGz = attached("bad.nrrd", h.substring(9) + "encoding: gzip\n", flipped);
        assertMessage(assertThrows(FileFormatException.class, () -> NrrdReader.open(badGz).readDefault(LoadProgress.NONE)), badGz,
                "corrupt gzip data");
        Path notGz = attached("not.nrrd", h.substring(9) + "encoding: gzip\n", new byte[200]);
        assertMessage(assertThrows(FileFormatException.class, () -> NrrdReader.open(notGz).readDefault(LoadProgress.NONE)), notGz,
                "corrupt gzip data");

        byte[] bz = bzip2(samples(DataType.SHORT, ByteOrder.LITTLE_ENDIAN, ramp(64, 0)));
        byte[] badBz = bz.clone();
        for (int i = 12; i < badBz.length - 4; i++) {
            badBz[i] ^= 0x33;
        }
        Path corruptBz = attached("bad-bz.nrrd", h.substring(9) + "encoding: bzip2\n", badBz);
        FileFormatException bzFault = assertThrows(FileFormatException.class, () -> NrrdReader.open(corruptBz).readDefault(LoadProgress.NONE));
        assertMessage(bzFault, corruptBz, "corrupt bzip2 data: ");
        assertFalse(bzFault.getMessage().contains("Exception"), bzFault.getMessage());
        assertEquals(bzFault.getMessage().indexOf("bad-bz.nrrd"), bzFault.getMessage().lastIndexOf("bad-bz.nrrd"), bzFault.getMessage());
        Path notBz = attached("not-bz.nrrd", h.substring(9) + "encoding: bzip2\n", "hello there".getBytes(StandardCharsets.ISO_8859_1));
        assertMessage(assertThrows(FileFormatException.class, () -> NrrdReader.open(notBz).readDefault(LoadProgress.NONE)), notBz,
                "corrupt bzip2 data");

        Path badAscii = attached("bad-ascii.nrrd", "dimension: 3\ntype: float\nsizes: 2 1 1\nencoding: ascii\n",
                "1.0 one".getBytes(StandardCharsets.ISO_8859_1));
        assertMessage(assertThrows(FileFormatException.class, () -> NrrdReader.open(badAscii).readDefault(LoadProgress.NONE)), badAscii,
                "'one' is not a number");
        Path shortAscii = attached("short-ascii.nrrd", "dimension: 3\ntype: float\nsizes: 2 2 1\nencoding: ascii\n",
                "1 2 3".getBytes(StandardCharsets.ISO_8859_1));
        assertMessage(assertThrows(FileFormatException.class, () -> NrrdReader.open(shortAscii).readDefault(LoadProgress.NONE)), shortAscii,
                "expected 4 values, found 3");
    }

    @Test
    void readRefusesAFieldOrStepItDoesNotHave() throws IOException {
        Path f = attached("one.nrrd", header("uchar", "raw", null, "2 2 2"), new byte[8]);
        Dataset d = NrrdReader.open(f);
        assertMessage(assertThrows(FileFormatException.class, () -> d.read("other", 0, LoadProgress.NONE)), f, "no field 'other'");
        assertMessage(assertThrows(FileFormatException.class, () -> d.read("ImageScalars", 1, LoadProgress.NONE)), f, "not step 1");
    }

    @Test
    void missingHeaderAndUnusableDataFileNameAreFileFormatExceptions() throws IOException {
        Path none = tmp.resolve("absent.nrrd");
        assertMessage(assertThrows(FileFormatException.class, () -> NrrdReader.open(none)), none, "cannot read");
        Path nul = text("nul.nhdr", header("uchar", "raw", null, "2 2 2") + "data file: bad\u0000name.raw\n");
        assertMessage(assertThrows(FileFormatException.class, () -> NrrdReader.open(nul)), nul, "cannot read");
    }

    @Test
    void cancelledLoadEndsInInterruptedIoException() throws IOException {
        Path f = attached("big.nrrd", header("float", "gzip", "little", "64 64 64 3", 4) + "kinds: space space space time\n",
                gzip(new byte[64 * 64 * 64 * 4 * 3]));
        Dataset d = NrrdReader.open(f);
        Thread.currentThread().interrupt();
        try {
            assertThrows(java.io.InterruptedIOException.class, () -> d.read("ImageScalars", 2, LoadProgress.NONE));
        } finally {
            Thread.interrupted();
        }
    }

    // ---------------------------------------------------------------------------------------------
    // time steps and components found by skipping through the data files

    /** {@code n} floats, value {@code base + i}. */
    private static byte[] floats(int n, int base) {
        return samples(DataType.FLOAT, ByteOrder.LITTLE_ENDIAN, ramp(n, base));
    }

    @Test
    void aStepOfASeriesOpensOnlyItsOwnFile() throws IOException {
        for (int t = 0; t < 3; t++) {
            Files.write(tmp.resolve("s" + t + ".raw"), floats(8, 100 * t));
        }
        Path f = text("steps.nhdr", header("float", "raw", "little", "2 2 2 3", 4) + "kinds: domain domain domain time\n"
                + "data file: LIST 3\ns0.raw\ns1.raw\ns2.raw\n");
        Dataset d = NrrdReader.open(f);
        Files.delete(tmp.resolve("s0.raw"));
        Files.delete(tmp.resolve("s1.raw"));
        assertArrayEquals(ramp(8, 200), d.read("ImageFile", 2, LoadProgress.NONE).values());
    }

    @Test
    void aStepInsideOneCompressedFileIsReachedBySkipping() throws IOException {
        // the skip runs through the decompressed stream, inside the one data file
        int n = 16 * 16 * 16;
        byte[] all = concat(concat(floats(n, 0), floats(n, 10_000)), floats(n, 20_000));
        Path f = attached("steps.nrrd", header("float", "gzip", "little", "16 16 16 3", 4) + "kinds: domain domain domain time\n", gzip(all));
        Dataset d = NrrdReader.open(f);
        String name = d.fields().get(0).name();
        assertArrayEquals(ramp(n, 20_000), d.read(name, 2, LoadProgress.NONE).values());
        assertArrayEquals(ramp(n, 10_000), d.read(name, 1, LoadProgress.NONE).values());
    }

    @Test
    void longSkipsCrossDataFilesAtAnyAlignmentAndLeaveNoFileOpen() throws IOException {
        // slices of 0.75 MiB, steps of two slices; the reader skips in bounded steps of 1 MiB, so the skip to
        // step 2 ends some of its steps inside a slice, some at a slice's end and some over whole slices
        int nx = 384;
        int ny = 512;
        int slice = nx * ny;
        StringBuilder list = new StringBuilder();
        for (int s = 0; s < 6; s++) {
            Files.write(tmp.resolve("z" + s + ".raw"), floats(slice, 1000 * s));
            list.append("z").append(s).append(".raw\n");
        }
        Path f = text("slices.nhdr", header("float", "raw", "little", nx + " " + ny + " 2 3", 4)
                + "kinds: domain domain domain time\ndata file: LIST 2\n" + list);
        Dataset d = NrrdReader.open(f);
                float[] v = d.read("ImageFile", 2, LoadProgress.NONE).values();
        assertEquals(0, OpenFiles.under(tmp), "every data file closed again");
        assertArrayEquals(ramp(slice, 4000), java.util.Arrays.copyOfRange(v, 0, slice));
        assertArrayEquals(ramp(slice, 5000), java.util.Arrays.copyOfRange(v, slice, 2 * slice));
    }

    @Test
    void everyEncodingsStreamsAreClosedAfterAReadAndAFault() throws IOException {
        Path ascii = attached("a.nrrd", header("float", "ascii", null, "2 2 2"), "1 2 3 4 5 6 7 8".getBytes(StandardCharsets.ISO_8859_1));
        Path hex = attached("h.nrrd", header("uchar", "hex", null, "2 2 2"), "0102030405060708".getBytes(StandardCharsets.ISO_8859_1));
        Path gz = attached("g.nrrd", header("float", "gzip", "little", "2 2 2"), gzip(floats(8, 1)));
        Path gzShort = attached("gs.nrrd", header("float", "gzip", "little", "2 2 2"), gzip(floats(7, 1)));
        for (Path f : List.of(ascii, hex, gz, gzShort)) {
            Dataset d = NrrdReader.open(f);
                        try {
                d.readDefault(LoadProgress.NONE);
            } catch (FileFormatException e) {
                assertTrue(f == gzShort, e.getMessage());
            }
            assertEquals(0, OpenFiles.under(tmp), f.getFileName() + " closed again");
        }
    }

    @Test
    void aDataFileCutShortAfterItWasOpenedIsReportedWhenRead() throws IOException {
        // the file's size was right when the header was read; someone shortened it since
        Files.write(tmp.resolve("tail.raw"), concat(new byte[] {1, 2, 3}, floats(8, 0)));
        Path tail = text("tail.nhdr", header("float", "raw", "little", "2 2 2") + "byte skip: -1\ndata file: tail.raw\n");
        Dataset dt = NrrdReader.open(tail);
        Files.write(tmp.resolve("tail.raw"), floats(5, 0));
        assertMessage(assertThrows(FileFormatException.class, () -> dt.readDefault(LoadProgress.NONE)), tail,
                "truncated data in tail.raw: expected 32 bytes, found 20");
        // three steps in one file, cut inside the second: the skip to the third runs out
        Files.write(tmp.resolve("steps.raw"), concat(concat(floats(8, 0), floats(8, 10)), floats(8, 20)));
        Path steps = text("steps.nhdr", header("float", "raw", "little", "2 2 2 3", 4) + "kinds: domain domain domain time\n"
                + "data file: steps.raw\n");
        Dataset ds = NrrdReader.open(steps);
        Files.write(tmp.resolve("steps.raw"), concat(floats(8, 0), floats(3, 10)));
        assertMessage(assertThrows(FileFormatException.class, () -> ds.read("ImageFile", 2, LoadProgress.NONE)), steps,
                "truncated data in steps.raw: expected 96 bytes, found 44");
        // attached data taken from the end of the file: what is left after the header is counted
        Path attachedTail = attached("tail.nrrd", header("float", "raw", "little", "2 2 2") + "byte skip: -1\n", floats(8, 0));
        long headerBytes = Files.size(attachedTail) - 32;
        Dataset da = NrrdReader.open(attachedTail);
        byte[] all = Files.readAllBytes(attachedTail);
        Files.write(attachedTail, java.util.Arrays.copyOf(all, (int) headerBytes + 12));
        assertMessage(assertThrows(FileFormatException.class, () -> da.readDefault(LoadProgress.NONE)), attachedTail,
                "truncated data: expected 32 bytes, found 12");
    }

    @Test
    void aStepAfterSkippedLinesIsReachedThroughWhatTheLinesLeftBuffered() throws IOException {
        // reading the skipped line fills the file's buffer; the skip to the step takes what is buffered first
        int n = 32 * 32 * 32;
        byte[] steps = concat(concat(floats(n, 0), floats(n, 50_000)), floats(n, 100_000));
        Files.write(tmp.resolve("lined.raw"), concat("a text line\n".getBytes(StandardCharsets.ISO_8859_1), steps));
        Path f = text("lined.nhdr", header("float", "raw", "little", "32 32 32 3", 4) + "kinds: domain domain domain time\n"
                + "line skip: 1\ndata file: lined.raw\n");
        Dataset d = NrrdReader.open(f);
        assertArrayEquals(ramp(n, 100_000), d.read("ImageFile", 2, LoadProgress.NONE).values());
        assertArrayEquals(ramp(n, 50_000), d.read("ImageFile", 1, LoadProgress.NONE).values());
    }

    @Test
    void rawDataBehindSkippedLinesAreMeasuredWhenRead() throws IOException {
        // how long the skipped lines are is known only when they are read: the truncation is found then, with
        // the data's own bytes counted
        Files.write(tmp.resolve("lines.raw"), "x\n\u0001\u0002\u0003".getBytes(StandardCharsets.ISO_8859_1));
        Path f = text("lines.nhdr", header("uchar", "raw", null, "2 2 2") + "line skip: 1\ndata file: lines.raw\n");
        Dataset d = NrrdReader.open(f);
        assertMessage(assertThrows(FileFormatException.class, () -> d.readDefault(LoadProgress.NONE)), f,
                "truncated data in lines.raw: expected 8 bytes, found 3");
    }

    @Test
    void skippedLinesMayHoldAnyByteAndAByteSkipAppliesToText() throws IOException {
        // a NUL inside a skipped line is part of it
        Path nul = attached("nul.nrrd", header("uchar", "raw", null, "2 2 1") + "line skip: 1\n",
                concat("one\u0000line\n".getBytes(StandardCharsets.ISO_8859_1), new byte[] {5, 6, 7, 8}));
        assertArrayEquals(new float[] {5, 6, 7, 8}, NrrdReader.open(nul).readDefault(LoadProgress.NONE).values());
        // for ascii data the byte skip counts the text's bytes, after the line skip
        Path ascii = attached("skip.nrrd", header("float", "ascii", null, "2 2 1") + "line skip: 1\nbyte skip: 3\n",
                "header of the text\n9999.5 -1 2 3".getBytes(StandardCharsets.ISO_8859_1));
        assertArrayEquals(new float[] {9.5f, -1, 2, 3}, NrrdReader.open(ascii).readDefault(LoadProgress.NONE).values());
    }

    @Test
    void byteSkipMinusOneFitsDataThatFillTheFileExactly() throws IOException {
        Path f = attached("exact.nrrd", header("float", "raw", "little", "2 2 2") + "byte skip: -1\n", floats(8, 3));
        assertArrayEquals(ramp(8, 3), NrrdReader.open(f).readDefault(LoadProgress.NONE).values());
    }

    @Test
    void asciiAndHexDataAtTheirEdges() throws IOException {
        // more values than the sizes need: the rest is not read (for hex a byte past the asked ones would overrun)
        Path extraAscii = attached("extra.nrrd", header("float", "ascii", null, "2 2 1"), "1 2 3 4 5 6".getBytes(StandardCharsets.ISO_8859_1));
        assertArrayEquals(new float[] {1, 2, 3, 4}, NrrdReader.open(extraAscii).readDefault(LoadProgress.NONE).values());
        Path extraHex = attached("extra-hex.nrrd", header("uchar", "hex", null, "2 2 1"), "0a0b0c0d0e0f".getBytes(StandardCharsets.ISO_8859_1));
        assertArrayEquals(new float[] {10, 11, 12, 13}, NrrdReader.open(extraHex).readDefault(LoadProgress.NONE).values());
        // more text than one read of the decoder takes: 70 x 64 x 64 values, over 1 MiB decoded
        int n = 70 * 64 * 64;
        StringBuilder text = new StringBuilder();
        for (int i = 0; i < n; i++) {
            text.append(i % 1000).append(i % 17 == 0 ? '\n' : ' ');
        }
        Path big = attached("big.nrrd", header("float", "ascii", null, "70 64 64"), text.toString().getBytes(StandardCharsets.ISO_8859_1));
        float[] v = NrrdReader.open(big).readDefault(LoadProgress.NONE).values();
        for (int i = 0; i < n; i++) {
            if (v[i] != i % 1000) {
                throw new AssertionError("value " + i + ": " + v[i]);
            }
        }
        // unsigned 64-bit values past the signed range, as text
        Path ulong = attached("ulong.nrrd", header("uint64", "ascii", null, "2 1 1"), "18446744073709551615 9223372036854775808"
                .getBytes(StandardCharsets.ISO_8859_1));
        assertArrayEquals(new float[] {1.8446744e19f, 9.223372e18f}, NrrdReader.open(ulong).readDefault(LoadProgress.NONE).values());
        // a NUL is not a separator, nor the end of the data
        faultAttachedData(header("float", "ascii", null, "2 2 1"), "1 2\u00003 4", "is not a number");
        faultAttachedData(header("uchar", "hex", null, "2 2 1"), "0102\u00000304", "not a hexadecimal digit");
        // hex cut inside its last byte, and a byte skip past the end of text data
        faultAttachedData(header("uchar", "hex", null, "2 2 1"), "0102030", "expected 4 bytes, found 3");
        faultAttachedData(header("uchar", "ascii", null, "2 2 1") + "byte skip: 100\n", "1 2 3 4", "ends within its byte skip of 100");
    }

    @Test
    void timeStepsAndComponentsUpToTheirLimits() throws IOException {
        int steps = NrrdReader.MAX_STEPS;
        Path atSteps = attached("steps.nrrd", header("uchar", "raw", null, "1 1 1 " + steps, 4) + "kinds: domain domain domain time\n",
                new byte[steps]);
        Dataset d = NrrdReader.open(atSteps);
        assertEquals(steps, d.steps());
        assertEquals(atSteps, d.file());
        faultAttached(header("uchar", "raw", null, "1 1 1 " + (steps + 1), 4) + "kinds: domain domain domain time\n",
                "axis 4 has " + (steps + 1) + " time steps, more than " + steps);
        int comps = NrrdReader.MAX_COMPONENTS;
        Path atComps = attached("comps.nrrd", header("uchar", "raw", null, comps + " 1 1 1", 4) + "kinds: list domain domain domain\n",
                new byte[comps]);
        assertEquals(comps + 1, NrrdReader.open(atComps).fields().size(), "each component and the magnitude");
        faultAttached(header("uchar", "raw", null, (comps + 1) + " 1 1 1", 4) + "kinds: list domain domain domain\n",
                "axis 1 has " + (comps + 1) + " components, more than " + comps);
    }

    @Test
    void aListOfTooFewFilesSaysHowManyItNames() throws IOException {
        Files.write(tmp.resolve("p0.raw"), new byte[4]);
        Files.write(tmp.resolve("p1.raw"), new byte[4]);
        faultRaw("NRRD0004\n" + header("uchar", "raw", null, "2 2 3") + "data file: LIST\np0.raw\np1.raw\n", "names 2 files");
    }

    // ---------------------------------------------------------------------------------------------
    // the header's text at its edges

    @Test
    void aFileThatCannotBeOpenedSaysWhyWithTheSystemsOwnWords() throws IOException {
        Path missing = tmp.resolve("missing.nhdr");
        Exception e = assertThrows(FileFormatException.class, () -> NrrdReader.open(missing));
        // the file named once, then the kind of fault (the exception's own message is only the path)
        assertEquals(missing + ": cannot read: no such file", e.getMessage());
    }

    @Test
    void whatIsNotNrrdIsSaidSoWhateverItsShape() throws IOException {
        // a blank first line (a line ending at the file's first byte), a short file, and a long one
        // without any line end, which is refused from its first bytes instead of read up to the header's limit
        for (byte[] content : new byte[][] {"\nNRRD0004\n".getBytes(StandardCharsets.ISO_8859_1), "\nab".getBytes(StandardCharsets.ISO_8859_1),
                "x".repeat(NrrdReader.MAX_HEADER_BYTES + 10).getBytes(StandardCharsets.ISO_8859_1)}) {
            Path f = tmp.resolve("not.nrrd");
            Files.write(f, content);
            assertMessage(assertThrows(FileFormatException.class, () -> NrrdReader.open(f)), f, "not a NRRD file");
        }
    }

    @Test
    void keyValuePairsAndEmptyValuesAreNotFaults() throws IOException {
        // key:=value pairs are not fields, whatever their key (a field's name, or twice the same); a field may be empty
        Path f = attached("pairs.nrrd", header("uchar", "raw", null, "2 1 1") + "type:=not a field\nnote:=1\nnote:=2\n"
                + "content:\n", new byte[] {7, 9});
        assertArrayEquals(new float[] {7, 9}, NrrdReader.open(f).readDefault(LoadProgress.NONE).values());
    }

    @Test
    void aLineWithNothingBeforeItsColonIsNoField() throws IOException {
        faultAttached(header("uchar", "raw", null, "2 1 1") + ": 3\n", "header line 6 is neither 'field: value' nor 'key:=value': ': 3'");
    }

    @Test
    void aQuotedLineIsShortenedPastSixtyCharacters() throws IOException {
        String sixty = "a".repeat(60);
        faultAttached(header("uchar", "raw", null, "2 1 1") + sixty + "\n", "'" + sixty + "'");
        faultAttached(header("uchar", "raw", null, "2 1 1") + sixty + "b\n", "'" + sixty + "...'");
    }

    @Test
    void aNumberedDataFileListMustLeadFromItsFirstToItsLast() throws IOException {
        // a step of the wrong sign is refused even when it is larger than the distance (1 to 0 by 5)
        faultAttached(header("uchar", "raw", null, "2 1 1") + "data file: f%d.raw 1 0 5\n", "step 5 does not lead from 1 to 0");
        faultAttached(header("uchar", "raw", null, "2 1 1") + "data file: f%d.raw 0 1 -5\n", "step -5 does not lead from 0 to 1");
        // up to the limit of files the list is taken (and then compared with the axis it covers), one more is refused
        int max = NrrdReader.MAX_DATA_FILES;
        Path atLimit = attached("limit.nrrd", header("uchar", "raw", null, "2 1 1") + "data file: f%d.raw 1 " + max + " 1 2\n", new byte[0]);
        String m = assertThrows(FileFormatException.class, () -> NrrdReader.open(atLimit)).getMessage();
        assertFalse(m.contains("more than " + max), m);
        faultAttached(header("uchar", "raw", null, "2 1 1") + "data file: f%d.raw 1 " + (max + 1) + " 1 2\n",
                "names " + (max + 1) + " files, more than " + max);
    }

    @Test
    void spaceDirectionsForEveryAxisOfA4DFileLeaveNoneForTime() throws IOException {
        faultAttached("dimension: 4\ntype: uchar\nsizes: 2 1 1 2\nencoding: raw\nspace dimension: 3\n"
                + "space directions: (1,0,0) (0,1,0) (0,0,1) (1,1,1)\n", "space directions give four spatial axes");
        // the kinds may say so too; a 4D file whose kinds leave an axis ('???', none) still takes the first as its fields
        faultAttached("dimension: 4\ntype: uchar\nsizes: 2 2 2 2\nencoding: raw\nkinds: domain domain space domain\n",
                "kinds give four spatial axes (domain or space)");
        Path unsaid = attached("unsaid.nrrd", "dimension: 4\ntype: uchar\nsizes: 2 2 2 2\nencoding: raw\nkinds: ??? domain domain domain\n",
                new byte[16]);
        assertEquals(3, NrrdReader.open(unsaid).fields().size(), "two components and their magnitude");
        // three axes named spatial and the last left unnamed, as unu join -incr and unu make -k write it: the last is
        // the other axis, and a last one gives time steps (it was taken as four components of a 2 x 2 x 3 grid)
        float[] all = new float[8 * 3];
        for (int i = 0; i < all.length; i++) {
            all[i] = i;
        }
        for (String kinds : new String[] {"domain domain domain ???", "space space space none"}) {
            Path last = attached("unnamed-last.nrrd", header("ushort", "raw", "little", "2 2 2 3", 4) + "kinds: " + kinds + "\n",
                    samples(DataType.USHORT, ByteOrder.LITTLE_ENDIAN, all));
            Dataset d = NrrdReader.open(last);
            assertArrayEquals(new int[] {2, 2, 2}, d.read("ImageScalars", 0, LoadProgress.NONE).dims(), kinds);
            assertEquals(3, d.steps(), kinds);
            assertArrayEquals(java.util.Arrays.copyOfRange(all, 16, 24), d.read("ImageScalars", 2, LoadProgress.NONE).values(), kinds);
        }
    }

    /**
     * A 4D image as ITK writes it (itk::NrrdImageIO): a space of four dimensions, four 4-vectors with time's (0, 0, 0, dt),
     * every kind domain, a 4D origin. Read as three spatial axes and time steps from the origin's fourth number by dt; a
     * file whose fourth dimension no axis runs along alone is refused, naming it.
     */
    @Test
    void aFourDimensionalImageAsItkWritesItGivesTimeSteps() throws IOException {
        float[] all = new float[8 * 3];
        for (int i = 0; i < all.length; i++) {
            all[i] = i;
        }
        Path itk = attached("itk4d.nrrd", header("short", "raw", "little", "2 2 2 3", 4) + "space dimension: 4\n"
                + "space directions: (2,0,0,0) (0,3,0,0) (0,0,4,0) (0,0,0,0.5)\nkinds: domain domain domain domain\n"
                + "space origin: (1,2,3,10)\n", samples(DataType.SHORT, ByteOrder.LITTLE_ENDIAN, all));
        Dataset d = NrrdReader.open(itk);
        assertEquals(List.of("ImageScalars"), d.fields().stream().map(FieldInfo::name).toList());
        assertArrayEquals(new double[] {10, 10.5, 11}, d.times(), 1e-12);
        Volume step1 = d.read("ImageScalars", 1, LoadProgress.NONE);
        assertArrayEquals(new int[] {2, 2, 2}, step1.dims());
        assertArrayEquals(new double[] {2, 3, 4}, step1.spacing(), 0);
        assertArrayEquals(new double[] {1, 2, 3}, step1.grid().worldFromVoxel(0, 0, 0), 0);
        assertArrayEquals(java.util.Arrays.copyOfRange(all, 8, 16), step1.values());
        // time first and no kinds: still time steps, not components
        Path first = attached("itk4d-first.nrrd", header("short", "raw", "little", "3 2 2 2", 4) + "space dimension: 4\n"
                + "space directions: (0,0,0,2) (1,0,0,0) (0,1,0,0) (0,0,1,0)\n", samples(DataType.SHORT, ByteOrder.LITTLE_ENDIAN, all));
        Dataset df = NrrdReader.open(first);
        assertEquals(List.of("ImageScalars"), df.fields().stream().map(FieldInfo::name).toList());
        assertArrayEquals(new double[] {0, 2, 4}, df.times(), 1e-12);
        faultAttached(header("short", "raw", "little", "2 2 2 3", 4) + "space dimension: 4\n"
                + "space directions: (2,0,0,0) (0,3,0,0) (0,0,4,0) (0,0,1,0.5)\n", "no axis runs along the fourth alone");
        faultAttached(header("short", "raw", "little", "2 2 2 3", 4) + "space dimension: 4\n"
                + "space directions: (2,0,0,0.1) (0,3,0,0) (0,0,4,0) (0,0,0,0.5)\n", "spatial axis 1 has a time part");
    }

    /**
     * A 2D image opens as a sheet one voxel thick (the README: a sheet draws as a plane): plain, with 3D space directions
     * (its third axis the normal of the two, of unit length), and in a space of two dimensions (placed at z = 0).
     */
    @Test
    void aTwoDimensionalImageOpensAsASheet() throws IOException {
        byte[] data = new byte[12];
        for (int i = 0; i < 12; i++) {
            data[i] = (byte) i;
        }
        Path plain = attached("plain2d.nrrd", "dimension: 2\ntype: uchar\nsizes: 4 3\nencoding: raw\nspacings: 0.5 2\n", data);
        Volume v = NrrdReader.open(plain).read("ImageScalars", 0, LoadProgress.NONE);
        assertArrayEquals(new int[] {4, 3, 1}, v.dims());
        assertArrayEquals(new double[] {0.5, 2, 1}, v.spacing(), 0);
        assertEquals(11, v.values()[11]);
        Path placed = attached("placed2d.nrrd", """
                dimension: 2
                type: uchar
                sizes: 4 3
                encoding: raw
                space: RAS
                space directions: (0,0.5,0) (-0.5,0,0)
                space origin: (10,20,30)
                """, data);
        Grid g = NrrdReader.open(placed).grid();
        assertArrayEquals(new double[] {10, 21.5, 30}, g.worldFromVoxel(3, 0, 0), 1e-12);
        assertArrayEquals(new double[] {9, 20, 30}, g.worldFromVoxel(0, 2, 0), 1e-12);
        assertArrayEquals(new double[] {10, 20, 31}, g.worldFromVoxel(0, 0, 1), 1e-12);
        Path flat = attached("flat2d.nrrd", """
                dimension: 2
                type: uchar
                sizes: 4 3
                encoding: raw
                space dimension: 2
                space directions: (2,0) (0,3)
                space origin: (5,6)
                """, data);
        Grid gf = NrrdReader.open(flat).grid();
        assertArrayEquals(new double[] {11, 12, 0}, gf.worldFromVoxel(3, 2, 0), 1e-12);
        faultAttached("dimension: 2\ntype: uchar\nsizes: 4 3\nencoding: raw\nspace: RAS\nspace directions: (1,0,0) (2,0,0)\n",
                "the two axes of a 2D file are parallel");
    }

    @Test
    void spaceDirectionsInASpaceOfTwoDimensionsAreRefusedAsSuch() throws IOException {
        faultAttached(header("uchar", "raw", null, "2 1 1") + "space dimension: 2\nspace directions: (1,0) (0,1) (1,1)\n",
                "space dimension 2 is not supported");
    }

    @Test
    void aSpacingOfZeroIsRefusedAsSuch() throws IOException {
        faultAttached(header("uchar", "raw", null, "2 2 2") + "spacings: 1 0 1\n", "spacing 2 must be positive: 0.0");
    }

    @Test
    void negativeSpacingsOnEveryAxisTurnTheGrid() throws IOException {
        Path f = attached("turned.nrrd", header("uchar", "raw", null, "2 2 2") + "spacings: -1 -2 -0.5\n", new byte[8]);
        Grid g = NrrdReader.open(f).grid();
        assertArrayEquals(new double[] {1, 2, 0.5}, g.spacing(), 0);
        assertArrayEquals(new double[] {-1, 0, 0, 0, -1, 0, 0, 0, -1}, g.direction(), 0);
    }

    // ---------------------------------------------------------------------------------------------
    // helpers

    private static String header(String type, String encoding, String endian, String sizes) {
        return header(type, encoding, endian, sizes, 3);
    }

    private static String header(String type, String encoding, String endian, String sizes, int dimension) {
        return "dimension: " + dimension + "\ntype: " + type + "\nsizes: " + sizes + "\nencoding: " + encoding + "\n"
                + (endian == null ? "" : "endian: " + endian + "\n");
    }

    /** A .nrrd with magic, the given fields, the blank line and the data. */
    private Path attached(String name, String fields, byte[] data) throws IOException {
        Path f = tmp.resolve(name);
        Files.write(f, concat(("NRRD0004\n" + fields + "\n").getBytes(StandardCharsets.ISO_8859_1), data));
        return f;
    }

    private Path text(String name, String s) throws IOException {
        Path f = tmp.resolve(name);
        Files.writeString(f, s.startsWith("NRRD") ? s : "NRRD0004\n" + s, StandardCharsets.ISO_8859_1);
        return f;
    }

    private void faultAttached(String fields, String phrase) throws IOException {
        Path f = attached("fault.nrrd", fields, new byte[64]);
        if (fields.startsWith("#")) {
            Files.write(f, concat(fields.getBytes(StandardCharsets.ISO_8859_1), new byte[64]));
        }
        assertReadRefused(f, phrase);
    }

    /** As {@link #faultAttached}, with the given text as the data. */
    private void faultAttachedData(String fields, String data, String phrase) throws IOException {
        assertReadRefused(attached("fault-data.nrrd", fields, data.getBytes(StandardCharsets.ISO_8859_1)), phrase);
    }

    private void faultRaw(String content, String phrase) throws IOException {
        Path f = tmp.resolve("fault-raw.nrrd");
        Files.writeString(f, content, StandardCharsets.ISO_8859_1);
        assertReadRefused(f, phrase);
    }

    /** Opening and reading {@code f} is refused with a one-line message naming it and saying {@code phrase}. */
    private static void assertReadRefused(Path f, String phrase) {
        assertMessage(assertThrows(FileFormatException.class, () -> NrrdReader.open(f).readDefault(LoadProgress.NONE), phrase), f, phrase);
    }

    private static void assertMessage(Exception e, Path file, String phrase) {
        String m = e.getMessage();
        assertTrue(m.startsWith(file.toString()), "names the file: " + m);
        assertTrue(m.contains(phrase), "says '" + phrase + "': " + m);
        assertFalse(m.contains("\n"), "one line: " + m);
    }

    private static float[] ramp(int n, float first) {
        float[] v = new float[n];
        for (int i = 0; i < n; i++) {
            v[i] = first + i;
        }
        return v;
    }

    private static byte[] samples(DataType t, ByteOrder order, float[] v) {
        ByteBuffer b = ByteBuffer.allocate(v.length * t.bytesPerSample()).order(order);
        for (float x : v) {
            put(b, t, x);
        }
        return b.array();
    }

    private static void put(ByteBuffer b, DataType t, double x) {
        switch (t) {
            case BYTE, CHAR -> b.put((byte) x);
            case SHORT, USHORT -> b.putShort((short) x);
            case INT, UINT -> b.putInt((int) x);
            case LONG, ULONG -> b.putLong((long) x);
            case FLOAT -> b.putFloat((float) x);
            case DOUBLE -> b.putDouble(x);
        }
    }

    private static byte[] concat(byte[] a, byte[] b) {
        byte[] r = java.util.Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, r, a.length, b.length);
        return r;
    }

    private static float[] concatFloats(float[] a, float[] b) {
        float[] r = java.util.Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, r, a.length, b.length);
        return r;
    }

    private static byte[] gzip(byte[] data) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (OutputStream z = new GZIPOutputStream(out)) {
            z.write(data);
        }
        return out.toByteArray();
    }

    private static byte[] bzip2(byte[] data) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (OutputStream z = new BZip2CompressorOutputStream(out)) {
            z.write(data);
        }
        return out.toByteArray();
    }
}
