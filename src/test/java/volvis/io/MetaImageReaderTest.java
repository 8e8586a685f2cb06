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
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import java.util.zip.Deflater;
import java.util.zip.DeflaterOutputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.TestData;
import volvis.volume.DataType;
import volvis.volume.Grid;
import volvis.volume.Volume;

class MetaImageReaderTest {
    @TempDir
    Path tmp;

    private static final String DIMS = "NDims = 3\nDimSize = 4 3 2\n";

    @Test
    void headMrVolumeMatchesVtkAndTheFldCopy() throws IOException {
        JsonObject all = TestData.expected();
        JsonObject e = all.getAsJsonObject("mhd/HeadMRVolume.mhd");
        Dataset d = MetaImageReader.open(TestData.dataset("mhd/HeadMRVolume.mhd"));
        assertEquals(e.get("format").getAsString(), d.format());
        JsonArray dims = e.getAsJsonArray("dims");
        assertArrayEquals(new int[] {dims.get(0).getAsInt(), dims.get(1).getAsInt(), dims.get(2).getAsInt()}, d.grid().dims());
        for (int a = 0; a < 3; a++) {
            assertEquals(e.getAsJsonArray("spacing").get(a).getAsDouble(), d.grid().spacing()[a], 1e-9);
            assertEquals(e.getAsJsonArray("origin").get(a).getAsDouble(), d.grid().origin()[a], 1e-9);
        }
        assertTrue(d.grid().isAxisAligned());
        String name = e.getAsJsonObject("fields").keySet().iterator().next();
        JsonObject fe = e.getAsJsonObject("fields").getAsJsonObject(name);
        assertEquals(List.of(name), d.fields().stream().map(FieldInfo::name).toList());
        assertEquals(fe.get("type").getAsString(), d.fields().get(0).type().cName());
        Volume v = d.read(name, 0, LoadProgress.NONE);
        double sum = 0;
        long nonzero = 0;
        for (float x : v.values()) {
            sum += x;
            nonzero += x != 0 ? 1 : 0;
        }
        assertEquals(fe.get("min").getAsDouble(), v.min(), 1e-6);
        assertEquals(fe.get("max").getAsDouble(), v.max(), 1e-6);
        assertEquals(fe.get("mean").getAsDouble(), sum / v.voxelCount(), 1e-5 * fe.get("mean").getAsDouble());
        assertEquals(fe.get("nonzero_fraction").getAsDouble(), nonzero / (double) v.voxelCount(), 1e-6);

        // the .fld copy has the same statistics in expected.json, so it should be the same voxels
        JsonObject fld = all.getAsJsonObject("fld/mri-head.fld").getAsJsonObject("fields").getAsJsonObject("(single)");
        for (String stat : new String[] {"min", "max", "mean", "nonzero_fraction"}) {
            assertEquals(fld.get(stat).getAsDouble(), fe.get(stat).getAsDouble(), 0, stat);
        }
        Volume avs = AvsReader.read(TestData.dataset("fld/mri-head.fld"), LoadProgress.NONE);
        assertArrayEquals(avs.dims(), v.dims());
        assertArrayEquals(avs.values(), v.values());
    }

    // ---- files written here ----

    private Path write(String name, byte[]... parts) throws IOException {
        Path p = tmp.resolve(name);
        Files.write(p, concat(parts));
        return p;
    }

    private static byte[] concat(byte[]... parts) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        for (byte[] p : parts) {
            out.writeBytes(p);
        }
        return out.toByteArray();
    }

    private static byte[] ascii(String s) {
        return s.getBytes(StandardCharsets.US_ASCII);
    }

    private static byte[] zlib(byte[] b) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (DeflaterOutputStream z = new DeflaterOutputStream(out, new Deflater(6))) {
            z.write(b);
        }
        return out.toByteArray();
    }

    /** {@code values} as samples of {@code bytes} bytes, integral or float. */
    private static byte[] samples(int bytes, boolean integral, ByteOrder order, double... values) {
        ByteBuffer b = ByteBuffer.allocate(values.length * bytes).order(order);
        for (double v : values) {
            if (!integral) {
                if (bytes == 4) {
                    b.putFloat((float) v);
                } else {
                    b.putDouble(v);
                }
                continue;
            }
            long l = v >= 0x1p63 ? (long) (v - 0x1p63) ^ Long.MIN_VALUE : (long) v;
            switch (bytes) {
                case 1 -> b.put((byte) l);
                case 2 -> b.putShort((short) l);
                case 4 -> b.putInt((int) l);
                default -> b.putLong(l);
            }
        }
        return b.array();
    }

    private static byte[] floats(double... v) {
        return samples(4, false, ByteOrder.LITTLE_ENDIAN, v);
    }

    private static double[] ramp(int n, double start, double step) {
        double[] v = new double[n];
        for (int i = 0; i < n; i++) {
            v[i] = start + i * step;
        }
        return v;
    }

    private static float[] asFloats(double[] v) {
        float[] f = new float[v.length];
        for (int i = 0; i < v.length; i++) {
            f[i] = (float) v[i];
        }
        return f;
    }

    private static float[] values(Dataset d, String field, int step) throws IOException {
        return d.read(field, step, LoadProgress.NONE).values();
    }

    @Test
    void mhaWithLocalData() throws IOException {
        double[] v = ramp(24, -2, 0.5);
        Path f = write("local.mha", ascii("ObjectType = Image\r\n" + DIMS + "ElementSpacing = 0.5 2 3\nOffset = 1 -2 3.5\n"
                + "CenterOfRotation = 0 0 0\nAnatomicalOrientation = RAI\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n"), floats(v));
        Dataset d = MetaImageReader.open(f);
        assertEquals("metaimage", d.format());
        assertEquals(List.of("MetaImage"), d.fields().stream().map(FieldInfo::name).toList());
        assertEquals(DataType.FLOAT, d.fields().get(0).type());
        Grid g = d.grid();
        assertArrayEquals(new int[] {4, 3, 2}, g.dims());
        assertArrayEquals(new double[] {0.5, 2, 3}, g.spacing(), 1e-12);
        assertArrayEquals(new double[] {1, -2, 3.5}, g.origin(), 1e-12);
        assertTrue(g.isAxisAligned());
        assertArrayEquals(new double[] {0}, d.times());
        assertArrayEquals(asFloats(v), values(d, "MetaImage", 0));
    }

    @Test
    void mhdWithDetachedFileAndHeaderSize() throws IOException {
        double[] v = ramp(24, 100, 7);
        write("vol.raw", new byte[10], samples(2, true, ByteOrder.LITTLE_ENDIAN, v));
        Path f = write("vol.mhd", ascii(DIMS + "ElementSize = 2 2 2\nHeaderSize = 10\nElementType = MET_SHORT\nElementDataFile = vol.raw\n"));
        Dataset d = MetaImageReader.open(f);
        assertArrayEquals(new double[] {2, 2, 2}, d.grid().spacing(), 0, "ElementSize when ElementSpacing is absent");
        assertEquals(DataType.SHORT, d.fields().get(0).type());
        assertArrayEquals(asFloats(v), values(d, "MetaImage", 0));
        // ElementSpacing wins over ElementSize
        Path g = write("vol2.mhd", ascii(DIMS + "ElementSize = 2 2 2\nElementSpacing = 1 1.5 3\nHeaderSize = 10\nElementType = MET_SHORT\n"
                + "ElementDataFile = vol.raw\n"));
        assertArrayEquals(new double[] {1, 1.5, 3}, MetaImageReader.open(g).grid().spacing(), 0);
    }

    @Test
    void headerSizeMinusOneTakesTheDataFromTheEnd() throws IOException {
        double[] v = ramp(24, 0, 3);
        write("tail.raw", ascii("some other header the reader must not see"), samples(1, true, ByteOrder.LITTLE_ENDIAN, v));
        Path f = write("tail.mhd", ascii(DIMS + "HeaderSize = -1\nElementType = MET_UCHAR\nElementDataFile = tail.raw\n"));
        assertArrayEquals(asFloats(v), values(MetaImageReader.open(f), "MetaImage", 0));
    }

    @Test
    void compressedDataWithAndWithoutItsSize() throws IOException {
        double[] v = ramp(24, -5, 0.25);
        byte[] z = zlib(floats(v));
        Path sized = write("z.mha", ascii(DIMS + "ElementType = MET_FLOAT\nCompressedData = True\nCompressedDataSize = " + z.length
                + "\nElementDataFile = LOCAL\n"), z, ascii("trailing bytes after the stream"));
        assertArrayEquals(asFloats(v), values(MetaImageReader.open(sized), "MetaImage", 0));
        Path unsized = write("z2.mha", ascii(DIMS + "ElementType = MET_FLOAT\nCompressedData = True\nElementDataFile = LOCAL\n"), z);
        assertArrayEquals(asFloats(v), values(MetaImageReader.open(unsized), "MetaImage", 0));
        write("z3.zraw", z);
        Path detached = write("z3.mhd", ascii(DIMS + "ElementType = MET_FLOAT\nCompressedData = True\nCompressedDataSize = " + z.length
                + "\nElementDataFile = z3.zraw\n"));
        assertArrayEquals(asFloats(v), values(MetaImageReader.open(detached), "MetaImage", 0));
    }

    @Test
    void everyReadClosesTheFilesItOpenedAndSoDoesAStepPastTheData() throws IOException {
        double[] v = ramp(24, 1, 1);
        byte[] z = zlib(floats(v));
        Path plain = write("c.mha", ascii(DIMS + "ElementType = MET_FLOAT\nElementDataFile = LOCAL\n"), floats(v));
        Path packed = write("cz.mha", ascii(DIMS + "ElementType = MET_FLOAT\nCompressedData = True\nElementDataFile = LOCAL\n"), z);
        for (Path f : List.of(plain, packed)) {
            Dataset d = MetaImageReader.open(f);
                        values(d, "MetaImage", 0);
            assertEquals(0, OpenFiles.under(tmp), f.getFileName() + ": closed again");
        }
        // four steps said, the compressed data hold one: the skip to step 3 runs out, and the file is closed
        Path short4 = write("c4.mha", ascii("NDims = 4\nDimSize = 4 3 2 4\nElementType = MET_FLOAT\nCompressedData = True\n"
                + "ElementDataFile = LOCAL\n"), z);
        Dataset d = MetaImageReader.open(short4);
                FileFormatException e = assertThrows(FileFormatException.class, () -> d.read("MetaImage", 3, LoadProgress.NONE));
        assertTrue(e.getMessage().contains("truncated data: step 3 starts at byte 288"), e.getMessage());
        assertEquals(0, OpenFiles.under(tmp), "closed after the fault");
    }

    @Test
    void fourDimensionsAreTimeSteps() throws IOException {
        double[] v = ramp(72, 0, 1);
        String head = "NDims = 4\nDimSize = 4 3 2 3\nElementSpacing = 1 1 1 0.25\nOffset = 0 0 0 10\nElementType = MET_FLOAT\n";
        for (boolean compressed : new boolean[] {false, true}) {
            byte[] data = compressed ? zlib(floats(v)) : floats(v);
            Path f = write("t" + compressed + ".mha", ascii(head + (compressed ? "CompressedData = True\n" : "") + "ElementDataFile = LOCAL\n"), data);
            Dataset d = MetaImageReader.open(f);
            assertEquals(3, d.steps());
            assertArrayEquals(new double[] {10, 10.25, 10.5}, d.times(), 1e-12);
            assertArrayEquals(asFloats(Arrays.copyOfRange(v, 48, 72)), values(d, "MetaImage", 2), "step 2, compressed " + compressed);
            assertArrayEquals(asFloats(Arrays.copyOfRange(v, 24, 48)), values(d, "MetaImage", 1));
        }
        Path plain = write("t0.mha", ascii("NDims = 4\nDimSize = 4 3 2 2\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n"),
                floats(Arrays.copyOf(v, 48)));
        assertArrayEquals(new double[] {0, 1}, MetaImageReader.open(plain).times(), "no time spacing: the index");
    }

    @Test
    void msbByteOrderEitherKey() throws IOException {
        double[] v = ramp(24, -1000, 97);
        for (String key : new String[] {"BinaryDataByteOrderMSB", "ElementByteOrderMSB"}) {
            Path f = write(key + ".mha", ascii(DIMS + "ElementType = MET_INT\n" + key + " = True\nElementDataFile = LOCAL\n"),
                    samples(4, true, ByteOrder.BIG_ENDIAN, v));
            assertArrayEquals(asFloats(v), values(MetaImageReader.open(f), "MetaImage", 0), key);
        }
        Path le = write("le.mha", ascii(DIMS + "ElementType = MET_INT\nBinaryDataByteOrderMSB = False\nElementDataFile = LOCAL\n"),
                samples(4, true, ByteOrder.LITTLE_ENDIAN, v));
        assertArrayEquals(asFloats(v), values(MetaImageReader.open(le), "MetaImage", 0));
    }

    @Test
    void transformMatrixListsEachAxisDirectionInTurn() throws IOException {
        // axis 0 points along world y, axis 1 along world z, axis 2 along world -x (ITK: numbers 3a..3a+2 are axis a)
        for (String key : new String[] {"TransformMatrix", "Rotation", "Orientation"}) {
            Path f = write(key + ".mha", ascii(DIMS + key + " = 0 1 0 0 0 1 -1 0 0\nElementSpacing = 2 3 4\nPosition = 10 20 30\n"
                    + "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n"), new byte[24]);
            Grid g = MetaImageReader.open(f).grid();
            assertArrayEquals(new double[] {0, 0, -1, 1, 0, 0, 0, 1, 0}, g.direction(), 1e-12, key);
            assertArrayEquals(new double[] {2, 3, 4}, g.spacing(), 1e-12);
            assertArrayEquals(new double[] {10, 22, 30}, g.worldFromVoxel(1, 0, 0), 1e-12);
            assertArrayEquals(new double[] {10, 20, 33}, g.worldFromVoxel(0, 1, 0), 1e-12);
            assertArrayEquals(new double[] {6, 20, 30}, g.worldFromVoxel(0, 0, 1), 1e-12);
        }
    }

    @Test
    void threeChannelsGiveComponentsAndMagnitude() throws IOException {
        // channel c of voxel i is 10 c + i, interleaved
        double[] v = new double[24 * 3];
        for (int i = 0; i < 24; i++) {
            for (int c = 0; c < 3; c++) {
                v[3 * i + c] = 10 * c + i;
            }
        }
        Path f = write("rgb.mha", ascii(DIMS + "ElementNumberOfChannels = 3\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n"), floats(v));
        Dataset d = MetaImageReader.open(f);
        assertEquals(List.of("MetaImage:0", "MetaImage:1", "MetaImage:2", "MetaImage:magnitude"),
                d.fields().stream().map(FieldInfo::name).toList());
        float[] c2 = values(d, "MetaImage:2", 0);
        float[] mag = values(d, "MetaImage:magnitude", 0);
        for (int i = 0; i < 24; i++) {
            assertEquals(20 + i, c2[i], 0);
            assertEquals(Math.sqrt(i * i + (10 + i) * (10 + i) + (20 + i) * (20 + i)), mag[i], 1e-4);
        }
    }

    @Test
    void listAndPatternOfSliceFiles() throws IOException {
        double[] v = ramp(24, 1, 1);
        for (int z = 0; z < 2; z++) {
            write("slice" + (z + 1) + ".raw", samples(2, true, ByteOrder.LITTLE_ENDIAN, Arrays.copyOfRange(v, 12 * z, 12 * z + 12)));
            write(String.format("s%03d.raw", 5 + 2 * z), samples(2, true, ByteOrder.LITTLE_ENDIAN, Arrays.copyOfRange(v, 12 * z, 12 * z + 12)));
        }
        Path list = write("list.mhd", ascii(DIMS + "ElementType = MET_USHORT\nElementDataFile = LIST\nslice1.raw\nslice2.raw\n"));
        assertArrayEquals(asFloats(v), values(MetaImageReader.open(list), "MetaImage", 0));
        Path list2d = write("list2d.mhd", ascii(DIMS + "ElementType = MET_USHORT\nElementDataFile = LIST 2D\r\nslice1.raw\r\n\r\nslice2.raw"));
        assertArrayEquals(asFloats(v), values(MetaImageReader.open(list2d), "MetaImage", 0));
        Path pattern = write("pattern.mhd", ascii(DIMS + "ElementType = MET_USHORT\nElementDataFile = s%03d.raw 5 7 2\n"));
        assertArrayEquals(asFloats(v), values(MetaImageReader.open(pattern), "MetaImage", 0));
    }

    @Test
    void byteOrderFlagsAreTrueFalseOneOrZero() throws IOException {
        double[] v = ramp(24, -1000, 97);
        for (String flag : new String[] {"1", "true", "TRUE"}) {
            Path f = write("msb" + flag + ".mha", ascii(DIMS + "ElementType = MET_INT\nElementByteOrderMSB = " + flag
                    + "\nElementDataFile = LOCAL\n"), samples(4, true, ByteOrder.BIG_ENDIAN, v));
            assertArrayEquals(asFloats(v), values(MetaImageReader.open(f), "MetaImage", 0), flag);
        }
        for (String flag : new String[] {"0", "false", "FALSE"}) {
            Path f = write("lsb" + flag + ".mha", ascii(DIMS + "ElementType = MET_INT\nElementByteOrderMSB = " + flag
                    + "\nElementDataFile = LOCAL\n"), samples(4, true, ByteOrder.LITTLE_ENDIAN, v));
            assertArrayEquals(asFloats(v), values(MetaImageReader.open(f), "MetaImage", 0), flag);
        }
        assertHas(fault(write("msbyes.mha", ascii(DIMS + "ElementType = MET_INT\nBinaryDataByteOrderMSB = yes\nElementDataFile = LOCAL\n"),
                new byte[96])), "BinaryDataByteOrderMSB = yes is not True or False");
    }

    @Test
    void anAnatomicalOrientationMakesTheFileLps() throws IOException {
        Path oriented = write("o.mha", ascii(DIMS + "AnatomicalOrientation = RAI\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"),
                new byte[24]);
        assertEquals("LPS", MetaImageReader.open(oriented).anatomicalFrame());
        Path plain = write("p.mha", ascii(DIMS + "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n"), new byte[24]);
        assertEquals(null, MetaImageReader.open(plain).anatomicalFrame());
    }

    @Test
    void channelsAndStepsAtTheirLimits() throws IOException {
        Path one = write("one.mha", ascii(DIMS + "ElementNumberOfChannels = 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"),
                new byte[24]);
        assertEquals(List.of("MetaImage"), MetaImageReader.open(one).fields().stream().map(FieldInfo::name).toList());
        int max = MetaImageReader.MAX_CHANNELS;
        Path most = write("most.mha", ascii(DIMS + "ElementNumberOfChannels = " + max + "\nElementType = MET_UCHAR\n"
                + "ElementDataFile = LOCAL\n"), new byte[24 * max]);
        assertEquals(max + 1, MetaImageReader.open(most).fields().size(), "each channel and the magnitude");
        assertHas(fault(write("over.mha", ascii(DIMS + "ElementNumberOfChannels = " + (max + 1) + "\nElementType = MET_UCHAR\n"
                + "ElementDataFile = LOCAL\n"), new byte[24])), "ElementNumberOfChannels = " + (max + 1) + " is out of range");
        assertHas(fault(write("none.mha", ascii(DIMS + "ElementNumberOfChannels = 0\nElementType = MET_UCHAR\n"
                + "ElementDataFile = LOCAL\n"), new byte[24])), "ElementNumberOfChannels = 0 is out of range");
        // as many steps as allowed is only short of data; one more is refused for itself
        long steps = MetaImageReader.MAX_STEPS;
        String m = fault(write("steps.mha", ascii("NDims = 4\nDimSize = 4 3 2 " + steps + "\nElementType = MET_UCHAR\n"
                + "ElementDataFile = LOCAL\n"), new byte[24]));
        assertFalse(m.contains("time steps is out of range"), m);
        assertHas(fault(write("steps2.mha", ascii("NDims = 4\nDimSize = 4 3 2 " + (steps + 1) + "\nElementType = MET_UCHAR\n"
                + "ElementDataFile = LOCAL\n"), new byte[24])), "time steps is out of range");
        assertHas(fault(write("steps0.mha", ascii("NDims = 4\nDimSize = 4 3 2 0\nElementType = MET_UCHAR\n"
                + "ElementDataFile = LOCAL\n"), new byte[24])), "DimSize");
    }

    @Test
    void sliceListsOfWholeVolumesAndStepsReadEachStepFromItsFiles() throws IOException {
        // 4 x 3 x 2 voxels, 2 steps: as two files of 3 dimensions, and as four 2D slices
        double[] v = ramp(48, 1, 1);
        write("vol0.raw", samples(2, true, ByteOrder.LITTLE_ENDIAN, Arrays.copyOfRange(v, 0, 24)));
        write("vol1.raw", samples(2, true, ByteOrder.LITTLE_ENDIAN, Arrays.copyOfRange(v, 24, 48)));
        for (int s = 0; s < 4; s++) {
            write("sl" + s + ".raw", samples(2, true, ByteOrder.LITTLE_ENDIAN, Arrays.copyOfRange(v, 12 * s, 12 * s + 12)));
        }
        String h4 = "NDims = 4\nDimSize = 4 3 2 2\nElementType = MET_USHORT\n";
        Dataset vols = MetaImageReader.open(write("vols.mhd", ascii(h4 + "ElementDataFile = LIST 3D\nvol0.raw\nvol1.raw\n")));
        Dataset slices = MetaImageReader.open(write("slices.mhd", ascii(h4 + "ElementDataFile = LIST 2D\nsl0.raw\nsl1.raw\nsl2.raw\nsl3.raw\n")));
        for (Dataset d : new Dataset[] {vols, slices}) {
            assertArrayEquals(asFloats(Arrays.copyOfRange(v, 24, 48)), values(d, "MetaImage", 1));
            assertArrayEquals(asFloats(Arrays.copyOfRange(v, 0, 24)), values(d, "MetaImage", 0));
        }
        // a 3D image in one file named by a list of one: files of as many dimensions as the image
        Path whole = write("whole.mhd", ascii(DIMS + "ElementType = MET_USHORT\nElementDataFile = LIST 3D\nvol0.raw\n"));
        assertArrayEquals(asFloats(Arrays.copyOfRange(v, 0, 24)), values(MetaImageReader.open(whole), "MetaImage", 0));
        assertHas(fault(write("four.mhd", ascii(DIMS + "ElementType = MET_USHORT\nElementDataFile = LIST 4D\nvol0.raw\n"))),
                "files of 4 dimensions in an image of 3");
        assertHas(fault(write("zero.mhd", ascii(DIMS + "ElementType = MET_USHORT\nElementDataFile = LIST 0D\nvol0.raw\n"))),
                "files of 0 dimensions in an image of 3");
        // too many digits for an int: named as the others are, not as corrupt compressed data
        Path huge = write("huge.mhd", ascii(DIMS + "ElementType = MET_USHORT\nElementDataFile = LIST 99999999999D\nvol0.raw\n"));
        assertHas(fault(huge), "huge.mhd", "ElementDataFile 99999999999D: files of 2147483647 dimensions in an image of 3");
    }

    @Test
    void cutShortCompressedDataSayWhatTheyNeeded() throws IOException {
        Path vec = write("cutvec.mha", ascii(DIMS + "ElementNumberOfChannels = 3\nCompressedData = True\nElementType = MET_FLOAT\n"
                + "ElementDataFile = LOCAL\n"), zlib(new byte[40]));
        for (String field : new String[] {"MetaImage:1", "MetaImage:magnitude"}) {
            FileFormatException e = assertThrows(FileFormatException.class, () -> MetaImageReader.open(vec).read(field, 0, LoadProgress.NONE));
            assertHas(e.getMessage(), "4 x 3 x 2 float x 3 components need 288 bytes, found 40");
        }
        Path scalar = write("cut.mha", ascii(DIMS + "CompressedData = True\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n"), zlib(new byte[12]));
        assertHas(fault(scalar), "4 x 3 x 2 float need 96 bytes, found 12");
    }

    @Test
    void headerSizeMinusOneTakesEachSliceFilesLastBytes() throws IOException {
        double[] v = ramp(24, 1, 1);
        for (int z = 0; z < 2; z++) {
            write("t" + z + ".raw", ascii("junk" + z), samples(2, true, ByteOrder.LITTLE_ENDIAN, Arrays.copyOfRange(v, 12 * z, 12 * z + 12)));
        }
        Path f = write("tails.mhd", ascii(DIMS + "HeaderSize = -1\nElementType = MET_USHORT\nElementDataFile = LIST\nt0.raw\nt1.raw\n"));
        assertArrayEquals(asFloats(v), values(MetaImageReader.open(f), "MetaImage", 0));
    }

    @Test
    void everyElementType() throws IOException {
        Object[][] cases = {
            {"MET_UCHAR", DataType.BYTE, 1, true, new double[] {0, 255, 128, 1, 2, 3}},
            {"MET_CHAR", DataType.CHAR, 1, true, new double[] {-128, 127, -1, 0, 1, 2}},
            {"MET_SHORT", DataType.SHORT, 2, true, new double[] {-32768, 32767, -1, 0, 1, 2}},
            {"MET_USHORT", DataType.USHORT, 2, true, new double[] {0, 65535, 32768, 1, 2, 3}},
            {"MET_INT", DataType.INT, 4, true, new double[] {-2147483648.0, 16777216, -1, 0, 1, 2}},
            {"MET_UINT", DataType.UINT, 4, true, new double[] {0, 4294967040.0, 2147483648.0, 1, 2, 3}},
            {"MET_LONG", DataType.INT, 4, true, new double[] {-2147483648.0, 16777216, -1, 0, 1, 2}},
            {"MET_ULONG", DataType.UINT, 4, true, new double[] {0, 4294967040.0, 2147483648.0, 1, 2, 3}},
            {"MET_LONG_LONG", DataType.LONG, 8, true, new double[] {-0x1p62, 0x1p40, -1, 0, 1, 2}},
            {"MET_ULONG_LONG", DataType.ULONG, 8, true, new double[] {0, 0x1p63, 0x1p64 - 0x1p40, 1, 2, 3}},
            {"MET_FLOAT", DataType.FLOAT, 4, false, new double[] {-1.5, 3e38, 0.25, 0, 1, 2}},
            {"MET_DOUBLE", DataType.DOUBLE, 8, false, new double[] {-1.5, 1e30, 1e-30, 0, 1, 2}},
        };
        for (Object[] c : cases) {
            double[] v = (double[]) c[4];
            Path f = write(c[0] + ".mha", ascii("NDims = 3\nDimSize = 3 2 1\nElementType = " + c[0] + "\nElementDataFile = LOCAL\n"),
                    samples((int) c[2], (boolean) c[3], ByteOrder.LITTLE_ENDIAN, v));
            Dataset d = MetaImageReader.open(f);
            assertEquals(c[1], d.fields().get(0).type(), (String) c[0]);
            assertArrayEquals(asFloats(v), values(d, "MetaImage", 0), (String) c[0]);
        }
    }

    @Test
    void looksLikeMetaImageWantsAKnownKeyFirst() {
        assertTrue(MetaImageReader.looksLikeMetaImage(ascii("ObjectType = Image\nNDims = 3\n")));
        assertTrue(MetaImageReader.looksLikeMetaImage(ascii("NDims = 3\nDimSize = 1 2 3\n")));
        assertTrue(MetaImageReader.looksLikeMetaImage(ascii("\n  ObjectType=Image\n")));
        assertFalse(MetaImageReader.looksLikeMetaImage(ascii("NRRD0004\ntype: short\n")));
        assertFalse(MetaImageReader.looksLikeMetaImage(ascii("# AVS field file\nndim=3\n")));
        assertFalse(MetaImageReader.looksLikeMetaImage(ascii("Colour = red\n")));
        assertFalse(MetaImageReader.looksLikeMetaImage(new byte[0]));
    }

    // ---- faults ----

    private static String fault(Path f) {
        FileFormatException e = assertThrows(FileFormatException.class, () -> MetaImageReader.open(f).read(
                MetaImageReader.open(f).defaultField(), 0, LoadProgress.NONE));
        assertFalse(e.getMessage().contains("\n"), e.getMessage());
        return e.getMessage();
    }

    private static void assertHas(String message, String... parts) {
        for (String p : parts) {
            assertTrue(message.contains(p), "'" + message + "' should contain '" + p + "'");
        }
    }

    @Test
    void notMetaImage() throws IOException {
        Path f = write("nrrd.mha", ascii("NRRD0004\ntype: short\n"));
        assertHas(fault(f), "nrrd.mha", "not a MetaImage file");
        Path bin = write("bin.mhd", ascii("NDims = 3\n"), new byte[] {1, 2, 3, 0, 0, '\n'});
        assertHas(fault(bin), "bin.mhd", "binary bytes before the ElementDataFile line");
        Path mesh = write("mesh.mha", ascii("ObjectType = Mesh\nNDims = 3\nElementDataFile = LOCAL\n"));
        assertHas(fault(mesh), "mesh.mha", "ObjectType = Mesh is not an image");
    }

    @Test
    void truncatedHeaderAndData() throws IOException {
        assertHas(fault(write("h.mha", ascii(DIMS + "ElementType = MET_FLOAT\n"))), "h.mha", "truncated header", "ElementDataFile");
        assertHas(fault(write("d.mha", ascii(DIMS + "ElementType = MET_FLOAT\nElementDataFile = LOCAL\n"), new byte[50])),
                "d.mha", "truncated data", "needs 96 bytes", "found 50");
        write("short.raw", new byte[40]);
        assertHas(fault(write("d.mhd", ascii(DIMS + "ElementType = MET_FLOAT\nElementDataFile = short.raw\n"))),
                "short.raw", "truncated data", "needs 96 bytes", "found 40");
        write("s1.raw", new byte[24]);
        write("s2.raw", new byte[20]);
        assertHas(fault(write("l.mhd", ascii(DIMS + "ElementType = MET_SHORT\nElementDataFile = LIST\ns1.raw\ns2.raw\n"))),
                "s2.raw", "truncated data", "needs 24 bytes", "found 20");
        assertHas(fault(write("l2.mhd", ascii(DIMS + "ElementType = MET_SHORT\nElementDataFile = LIST\ns1.raw\n"))),
                "l2.mhd", "names 1 files, the image needs 2");
        byte[] z = zlib(floats(ramp(24, 0, 1)));
        assertHas(fault(write("zs.mha", ascii(DIMS + "ElementType = MET_FLOAT\nCompressedData = True\nCompressedDataSize = "
                + (z.length + 100) + "\nElementDataFile = LOCAL\n"), z)), "zs.mha", "truncated data", "CompressedDataSize says", "found " + z.length);
        // a zlib stream cut short: the decoder reports how much it inflated
        byte[] half = zlib(floats(ramp(24, 0, 1)));
        half = Arrays.copyOf(half, half.length / 2);
        String m = fault(write("zc.mha", ascii(DIMS + "ElementType = MET_FLOAT\nCompressedData = True\nElementDataFile = LOCAL\n"), half));
        assertHas(m, "zc.mha", "truncated data", "need 96 bytes");
    }

    @Test
    void dataSegmentsAtTheirLimits() throws IOException {
        double[] v = ramp(24, 0, 3);
        byte[] data = samples(1, true, ByteOrder.LITTLE_ENDIAN, v);
        // a detached file exactly as long as the header size and the data: read; one byte shorter: refused
        write("exact.raw", new byte[10], data);
        Path exact = write("exact.mhd", ascii(DIMS + "HeaderSize = 10\nElementType = MET_UCHAR\nElementDataFile = exact.raw\n"));
        assertArrayEquals(asFloats(v), values(MetaImageReader.open(exact), "MetaImage", 0));
        write("short1.raw", new byte[10], Arrays.copyOf(data, data.length - 1));
        assertHas(fault(write("short1.mhd", ascii(DIMS + "HeaderSize = 10\nElementType = MET_UCHAR\nElementDataFile = short1.raw\n"))),
                "short1.raw", "truncated data", "needs 24 bytes", "found 23");
        // HeaderSize -1: the data are the file's last bytes; a file exactly as long as the data, and one byte short
        write("all.raw", data);
        Path all = write("all.mhd", ascii(DIMS + "HeaderSize = -1\nElementType = MET_UCHAR\nElementDataFile = all.raw\n"));
        assertArrayEquals(asFloats(v), values(MetaImageReader.open(all), "MetaImage", 0));
        write("few.raw", Arrays.copyOf(data, data.length - 1));
        assertHas(fault(write("few.mhd", ascii(DIMS + "HeaderSize = -1\nElementType = MET_UCHAR\nElementDataFile = few.raw\n"))),
                "few.raw", "truncated data", "needs 24 bytes");
        // HeaderSize -1 with compressed data needs the compressed size
        assertHas(fault(write("zneed.mha", ascii(DIMS + "HeaderSize = -1\nElementType = MET_UCHAR\nCompressedData = True\nElementDataFile = LOCAL\n"),
                zlib(data))), "zneed.mha", "HeaderSize = -1 with CompressedData needs CompressedDataSize");
        // HeaderSize -1 with the compressed size: the stream is the file's tail
        byte[] z = zlib(data);
        write("ztail.zraw", ascii("a preamble"), z);
        Path ztail = write("ztail.mhd", ascii(DIMS + "HeaderSize = -1\nElementType = MET_UCHAR\nCompressedData = True\nCompressedDataSize = "
                + z.length + "\nElementDataFile = ztail.zraw\n"));
        assertArrayEquals(asFloats(v), values(MetaImageReader.open(ztail), "MetaImage", 0));
    }

    @Test
    void corruptZlibStream() throws IOException {
        double[] v = new double[32 * 32 * 32];
        Random r = new Random(3);
        for (int i = 0; i < v.length; i++) {
            v[i] = r.nextInt(40);
        }
        byte[] z = zlib(floats(v));
        byte[] junk = new byte[z.length - 40];
        r.nextBytes(junk);
        System.arraycopy(junk, 0, z, 40, junk.length);
        Path f = write("bad.mha", ascii("NDims = 3\nDimSize = 32 32 32\nElementType = MET_FLOAT\nCompressedData = True\n"
                + "ElementDataFile = LOCAL\n"), z);
        assertHas(fault(f), "bad.mha", "corrupt zlib data");
        Path g = write("bad2.mha", ascii(DIMS + "ElementType = MET_FLOAT\nCompressedData = True\nElementDataFile = LOCAL\n"),
                ascii("this is no zlib stream at all, just text"));
        assertHas(fault(g), "bad2.mha", "corrupt zlib data");
    }

    @Test
    void dimsThatOverflowOrExceedTheHeap() throws IOException {
        assertHas(fault(write("o.mha", ascii("NDims = 3\nDimSize = 3000000 3000000 3000000\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"))),
                "o.mha", "more voxels than a volume can hold");
        // compressed without a size, so no file size gives the lie away first: 2e9 voxels do not fit a 3 GB heap
        Path big = write("big.mha", ascii("NDims = 3\nDimSize = 2000 2000 500\nElementType = MET_UCHAR\nCompressedData = True\n"
                + "ElementDataFile = LOCAL\n"), zlib(new byte[100]));
        assertHas(fault(big), "big.mha", "2000 x 2000 x 500 voxels needs", "raise -Xmx");
        assertHas(fault(write("z.mha", ascii("NDims = 3\nDimSize = 4 0 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"))),
                "z.mha", "must each be positive");
    }

    @Test
    void unknownTypeMissingFileAndOtherRefusals() throws IOException {
        assertHas(fault(write("t.mha", ascii(DIMS + "ElementType = MET_FLOAT_MATRIX\nElementDataFile = LOCAL\n"), new byte[96])),
                "t.mha", "unknown ElementType 'MET_FLOAT_MATRIX'");
        assertHas(fault(write("m.mhd", ascii(DIMS + "ElementType = MET_FLOAT\nElementDataFile = nothere.raw\n"))),
                "m.mhd", "missing data file 'nothere.raw'");
        assertHas(fault(write("p.mhd", ascii(DIMS + "ElementType = MET_FLOAT\nElementDataFile = gone%02d.raw 1 2 1\n"))),
                "p.mhd", "missing data file 'gone01.raw'");
        assertHas(fault(write("one.mha", ascii("NDims = 1\nDimSize = 4\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n"), new byte[16])),
                "one.mha", "1D images are not supported");
        assertHas(fault(write("wrap.mha", ascii("NDims = 4294967299\nDimSize = 4 3 2\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n"),
                new byte[96])), "wrap.mha", "NDims = 4294967299 is not supported");
        assertHas(fault(write("many.mhd", ascii("NDims = 3\nDimSize = 1 1 2000000000\nElementType = MET_UCHAR\n"
                + "ElementDataFile = s%d.raw 1 2000000000 1\n"))), "many.mhd", "would name 2000000000 files");
        assertHas(fault(write("nd.mha", ascii("DimSize = 4 3 2\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n"), new byte[96])),
                "nd.mha", "missing NDims");
        assertHas(fault(write("ds.mha", ascii("NDims = 3\nDimSize = 4 3\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n"), new byte[96])),
                "ds.mha", "DimSize needs 3 numbers");
        assertHas(fault(write("sp.mha", ascii(DIMS + "ElementSpacing = 1 0 1\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n"), new byte[96])),
                "sp.mha", "ElementSpacing 2 = 0.0 must be positive");
        assertHas(fault(write("tm.mha", ascii(DIMS + "TransformMatrix = 1 0 0 1 0 0 0 0 1\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n"),
                new byte[96])), "tm.mha", "TransformMatrix", "singular");
        assertHas(fault(write("asc.mha", ascii(DIMS + "BinaryData = False\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n1 2 3\n"))),
                "asc.mha", "BinaryData = False");
    }

    /** Mangled headers give a FileFormatException or a volume, never another exception. */
    @Test
    void mangledFilesFailOnlyWithFileFormatException() throws IOException {
        byte[] head = ascii("ObjectType = Image\nNDims = 4\nDimSize = 4 3 2 2\nElementSpacing = 1 2 3 1\nOffset = 1 2 3 4\n"
                + "TransformMatrix = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nElementNumberOfChannels = 2\nElementType = MET_SHORT\n"
                + "CompressedData = True\nElementDataFile = LOCAL\n");
        byte[] data = zlib(samples(2, true, ByteOrder.LITTLE_ENDIAN, ramp(96, 0, 1)));
        byte[] whole = concat(head, data);
        String alphabet = "0123456789 -=.\nXLa%";
        Random r = new Random(11);
        for (int trial = 0; trial < 300; trial++) {
            byte[] b = whole.clone();
            for (int k = 0; k < 1 + r.nextInt(3); k++) {
                int at = r.nextInt(b.length);
                b[at] = at < head.length ? (byte) alphabet.charAt(r.nextInt(alphabet.length())) : (byte) r.nextInt(256);
            }
            if (trial % 4 == 0) {
                b = Arrays.copyOf(b, r.nextInt(b.length + 1));
            }
            Path f = write("m.mha", b);
            try {
                Dataset d = MetaImageReader.open(f);
                for (FieldInfo fi : d.fields()) {
                    d.read(fi.name(), d.steps() - 1, LoadProgress.NONE);
                }
            } catch (FileFormatException e) {
                assertTrue(e.getMessage().contains("m.mha"), e.getMessage());
            }
        }
    }

    // ---- limits met exactly and the messages at them

    @Test
    void aHeaderWhoseLastLineHasNoLineBreakIsRead() throws IOException {
        double[] v = ramp(24, 0, 1);
        write("nobreak.raw", samples(1, true, ByteOrder.LITTLE_ENDIAN, v));
        Path f = write("nobreak.mhd", ascii(DIMS + "ElementType = MET_UCHAR\nElementDataFile = nobreak.raw"));
        assertArrayEquals(asFloats(v), values(MetaImageReader.open(f), "MetaImage", 0));
    }

    @Test
    void aLineWithoutEqualsIsQuotedUpToSixtyCharacters() throws IOException {
        String sixty = "x".repeat(60);
        Path whole = write("q60.mha", ascii("NDims = 3\n" + sixty + "\n"));
        assertEquals(whole + ": header line without '=': '" + sixty + "'", fault(whole));
        Path cut = write("q61.mha", ascii("NDims = 3\n" + sixty + "y\n"));
        assertEquals(cut + ": header line without '=': '" + sixty + "...'", fault(cut));
    }

    @Test
    void dimSizesPastTheLargestIntAreTooLargeOnEveryAxis() throws IOException {
        for (int axis = 1; axis <= 4; axis++) {
            long[] d = {1, 1, 1, 1};
            d[axis - 1] = Integer.MAX_VALUE + 1L;
            String sizes = d[0] + " " + d[1] + " " + d[2] + " " + d[3];
            Path over = write("over" + axis + ".mha", ascii("NDims = 4\nDimSize = " + sizes + "\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"));
            assertEquals(over + ": DimSize " + axis + " = 2147483648 is too large", fault(over));
        }
        // the largest int itself passes this check and is then too many voxels
        Path most = write("most.mha", ascii("NDims = 3\nDimSize = 1 2147483647 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"));
        assertEquals(most + ": dims 1 x 2147483647 x 1 give more voxels than a volume can hold (at most 2147483639)", fault(most));
    }

    @Test
    void anElementSizeOfTooFewNumbersIsNamedAsSuch() throws IOException {
        Path f = write("es.mha", ascii(DIMS + "ElementSize = 1 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"), new byte[24]);
        assertEquals(f + ": ElementSize needs 3 numbers: '1 2'", fault(f));
    }

    @Test
    void anArrayElementTypeIsItsScalarType() throws IOException {
        double[] v = ramp(24, -12, 1);
        Path f = write("arr.mha", ascii(DIMS + "ElementType = MET_SHORT_ARRAY\nElementDataFile = LOCAL\n"),
                samples(2, true, ByteOrder.LITTLE_ENDIAN, v));
        Dataset d = MetaImageReader.open(f);
        assertEquals(DataType.SHORT, d.fields().get(0).type());
        assertArrayEquals(asFloats(v), values(d, "MetaImage", 0));
    }

    @Test
    void aStepPastTheLastIsRefusedInTheRightNumber() throws IOException {
        Path one = write("one.mha", ascii(DIMS + "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n"), new byte[24]);
        Dataset d = MetaImageReader.open(one);
        assertEquals(one, d.file());
        assertEquals(one + ": has 1 time step, not step 1",
                assertThrows(FileFormatException.class, () -> d.read("MetaImage", 1, LoadProgress.NONE)).getMessage());
        Path three = write("three.mha", ascii("NDims = 4\nDimSize = 4 3 2 3\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"), new byte[72]);
        Dataset d3 = MetaImageReader.open(three);
        assertEquals(three + ": has 3 time steps, not step 3",
                assertThrows(FileFormatException.class, () -> d3.read("MetaImage", 3, LoadProgress.NONE)).getMessage());
    }

    @Test
    void aCompressedSizeOfZeroIsNoData() throws IOException {
        byte[] z = zlib(floats(ramp(24, 0, 1)));
        // from the end of the file (HeaderSize -1) and after the header: zero bytes of stream either way
        for (String headerSize : new String[] {"HeaderSize = -1\n", ""}) {
            Path f = write("z0.mha", ascii(DIMS + headerSize + "ElementType = MET_FLOAT\nCompressedData = True\nCompressedDataSize = 0\n"
                    + "ElementDataFile = LOCAL\n"), z);
            String m = fault(f);
            assertHas(m, "z0.mha", "truncated data");
            assertFalse(m.contains("needs CompressedDataSize"), m);
        }
    }

    @Test
    void patternsOfThreeTokensAndTheirLastNumberAreRefused() throws IOException {
        Path three = write("p3.mhd", ascii(DIMS + "ElementType = MET_UCHAR\nElementDataFile = s%d.raw 1 2\n"));
        assertEquals(three + ": ElementDataFile pattern needs 'pattern min max step': 's%d.raw 1 2'", fault(three));
        // three tokens whose last looks like a dimension count are still too few
        Path nineD = write("p9.mhd", ascii(DIMS + "ElementType = MET_UCHAR\nElementDataFile = s%d.raw 1 9D\n"));
        assertEquals(nineD + ": ElementDataFile pattern needs 'pattern min max step': 's%d.raw 1 9D'", fault(nineD));
    }

    @Test
    void aPatternThatStepsFromOneNamesItsFilesByTheStep() throws IOException {
        double[] v = ramp(24, 1, 1);
        // 1 to 4 by 3: two files, s1 and s4
        write("s1.raw", samples(1, true, ByteOrder.LITTLE_ENDIAN, Arrays.copyOfRange(v, 0, 12)));
        write("s4.raw", samples(1, true, ByteOrder.LITTLE_ENDIAN, Arrays.copyOfRange(v, 12, 24)));
        Path f = write("step3.mhd", ascii(DIMS + "ElementType = MET_UCHAR\nElementDataFile = s%d.raw 1 4 3\n"));
        assertArrayEquals(asFloats(v), values(MetaImageReader.open(f), "MetaImage", 0));
    }

    @Test
    void filesOfOneDimensionAreRows() throws IOException {
        double[] v = ramp(24, 1, 1);
        StringBuilder list = new StringBuilder();
        for (int row = 0; row < 6; row++) {
            write("row" + row + ".raw", samples(1, true, ByteOrder.LITTLE_ENDIAN, Arrays.copyOfRange(v, 4 * row, 4 * row + 4)));
            list.append("row").append(row).append(".raw\n");
        }
        Path f = write("rows.mhd", ascii(DIMS + "ElementType = MET_UCHAR\nElementDataFile = LIST 1D\n" + list));
        assertArrayEquals(asFloats(v), values(MetaImageReader.open(f), "MetaImage", 0));
    }

    @Test
    void aPatternOfAsManyFilesAsAllowedIsNamedInFull() throws IOException {
        long max = MetaImageReader.MAX_SLICE_FILES;
        Path most = write("most.mhd", ascii("NDims = 3\nDimSize = 1 1 " + max + "\nElementType = MET_UCHAR\nElementDataFile = s%d.raw 1 " + max + " 1\n"));
        assertHas(fault(most), "most.mhd", "missing data file 's1.raw'");
        Path over = write("over.mhd", ascii("NDims = 3\nDimSize = 1 1 " + (max + 1) + "\nElementType = MET_UCHAR\nElementDataFile = s%d.raw 1 "
                + (max + 1) + " 1\n"));
        assertEquals(over + ": ElementDataFile pattern would name 1048577 files, more than 1048576", fault(over));
    }

    @Test
    void aShortSliceFileAfterAHeaderSizeSaysWhatFollowsTheHeader() throws IOException {
        write("h1.raw", new byte[10 + 12]);
        write("h2.raw", new byte[10 + 5]);
        Path f = write("hs.mhd", ascii(DIMS + "HeaderSize = 10\nElementType = MET_UCHAR\nElementDataFile = LIST\nh1.raw\nh2.raw\n"));
        assertEquals(f + ": data file " + tmp.resolve("h2.raw").toAbsolutePath() + ": truncated data: the header needs 12 bytes from offset 10, found 5",
                fault(f));
    }
    /**
     * A 2D image (NDims = 2) opens as a sheet one voxel thick along z: its spacing, offset and 2 x 2 matrix in the x-y plane,
     * spacing 1 and z = 0 for the axis it lacks (the README: a sheet draws as a plane).
     */
    @Test
    void aTwoDimensionalImageOpensAsASheet() throws IOException {
        float[] v = new float[12];
        for (int i = 0; i < v.length; i++) {
            v[i] = i;
        }
        java.nio.ByteBuffer b = java.nio.ByteBuffer.allocate(48).order(java.nio.ByteOrder.LITTLE_ENDIAN);
        for (float x : v) {
            b.putFloat(x);
        }
        Path f = write("two.mha", ascii("""
                NDims = 2
                DimSize = 4 3
                ElementSpacing = 0.5 2
                Offset = 10 20
                TransformMatrix = 0 1 -1 0
                ElementType = MET_FLOAT
                ElementDataFile = LOCAL
                """), b.array());
        Dataset d = MetaImageReader.open(f);
        Volume sheet = d.read(d.fields().get(0).name(), 0, LoadProgress.NONE);
        assertArrayEquals(new int[] {4, 3, 1}, sheet.dims());
        assertArrayEquals(v, sheet.values());
        // axis 0 along world +y (0.5 a step), axis 1 along world -x (2 a step)
        assertArrayEquals(new double[] {10, 20, 0}, sheet.grid().worldFromVoxel(0, 0, 0), 1e-12);
        assertArrayEquals(new double[] {10, 21.5, 0}, sheet.grid().worldFromVoxel(3, 0, 0), 1e-12);
        assertArrayEquals(new double[] {6, 20, 0}, sheet.grid().worldFromVoxel(0, 2, 0), 1e-12);
    }
}
