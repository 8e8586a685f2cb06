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
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import java.util.zip.GZIPInputStream;
import java.util.zip.GZIPOutputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.TestData;
import volvis.volume.DataType;
import volvis.volume.Grid;
import volvis.volume.Volume;

class NiftiReaderTest {
    @TempDir
    Path tmp;

    // ---- the shared files, against what VTK 9.7 read ----

    @Test
    void mniT1MatchesVtkAndTheFldCopy() throws IOException {
        Path f = TestData.dataset("nifti/mni-t1.nii.gz");
        Dataset d = NiftiReader.open(f);
        Volume v = checkAgainstExpected(d, "nifti/mni-t1.nii.gz");
        checkGridAgainstSform(f, d.grid());
        Volume fld = AvsReader.read(TestData.dataset("fld/mni-t1.fld"), LoadProgress.NONE);
        assertArrayEquals(fld.dims(), v.dims());
        assertArrayEquals(fld.values(), v.values(), "the NIfTI and the AVS copy of the template hold the same voxels");
    }

    @Test
    void bigEndianAvg152MatchesVtk() throws IOException {
        Path f = TestData.dataset("nifti/avg152T1_RL.nii.gz");
        byte[] h = gunzipHead(f);
        assertEquals(348, ByteBuffer.wrap(h).order(ByteOrder.BIG_ENDIAN).getInt(0), "the shared file is big endian");
        Dataset d = NiftiReader.open(f);
        checkAgainstExpected(d, "nifti/avg152T1_RL.nii.gz");
        checkGridAgainstSform(f, d.grid());
    }

    private static Volume checkAgainstExpected(Dataset d, String key) throws IOException {
        JsonObject e = TestData.expected().getAsJsonObject(key);
        assertEquals("nifti", d.format());
        assertEquals(e.get("format").getAsString(), d.format());
        JsonArray dims = e.getAsJsonArray("dims");
        assertArrayEquals(new int[] {dims.get(0).getAsInt(), dims.get(1).getAsInt(), dims.get(2).getAsInt()}, d.grid().dims());
        JsonArray sp = e.getAsJsonArray("spacing");
        for (int a = 0; a < 3; a++) {
            assertEquals(sp.get(a).getAsDouble(), d.grid().spacing()[a], 1e-6, key + " spacing " + a);
        }
        String name = e.getAsJsonObject("fields").keySet().iterator().next();
        JsonObject fe = e.getAsJsonObject("fields").getAsJsonObject(name);
        assertEquals(List.of(name), d.fields().stream().map(FieldInfo::name).toList());
        assertEquals(fe.get("type").getAsString(), d.fields().get(0).type().cName());
        assertEquals(1, d.steps());
        Volume v = d.read(name, 0, LoadProgress.NONE);
        assertEquals(fe.get("min").getAsDouble(), v.min(), 1e-6);
        assertEquals(fe.get("max").getAsDouble(), v.max(), 1e-6);
        double sum = 0;
        long nonzero = 0;
        for (float x : v.values()) {
            sum += x;
            nonzero += x != 0 ? 1 : 0;
        }
        assertEquals(fe.get("mean").getAsDouble(), sum / v.voxelCount(), 1e-5 * Math.max(1, fe.get("mean").getAsDouble()));
        assertEquals(fe.get("nonzero_fraction").getAsDouble(), nonzero / (double) v.voxelCount(), 1e-5);
        return v;
    }

    /**
     * VTK's reader reports origin 0 and keeps the sform as a separate matrix, so expected.json's origin
     * is not ours: we put the sform's translation into the grid's origin. So the grid is checked
     * against the sform read here from the header bytes, independently of the reader.
     */
    private static void checkGridAgainstSform(Path f, Grid g) throws IOException {
        byte[] h = gunzipHead(f);
        ByteOrder o = ByteBuffer.wrap(h).order(ByteOrder.LITTLE_ENDIAN).getInt(0) == 348 ? ByteOrder.LITTLE_ENDIAN : ByteOrder.BIG_ENDIAN;
        ByteBuffer b = ByteBuffer.wrap(h).order(o);
        assertTrue(b.getShort(254) > 0, "the shared files carry an sform");
        double[] srow = new double[12];
        for (int i = 0; i < 12; i++) {
            srow[i] = b.getFloat(280 + 4 * i);
        }
        int[] n = g.dims();
        for (int[] ijk : new int[][] {{0, 0, 0}, {n[0] - 1, 0, 0}, {0, n[1] - 1, 0}, {0, 0, n[2] - 1}, {3, 5, 7}}) {
            double[] w = g.worldFromVoxel(ijk[0], ijk[1], ijk[2]);
            for (int r = 0; r < 3; r++) {
                double expected = srow[4 * r] * ijk[0] + srow[4 * r + 1] * ijk[1] + srow[4 * r + 2] * ijk[2] + srow[4 * r + 3];
                assertEquals(expected, w[r], 1e-4, f.getFileName() + " world " + r + " of voxel " + Arrays.toString(ijk));
            }
        }
    }

    private static byte[] gunzipHead(Path f) throws IOException {
        try (InputStream in = new GZIPInputStream(Files.newInputStream(f))) {
            return in.readNBytes(348);
        }
    }

    // ---- files written here ----

    /** A NIfTI header as the test writes it: every field settable, defaults a plain 3D float volume. */
    static final class Nii {
        int version = 1;
        ByteOrder order = ByteOrder.LITTLE_ENDIAN;
        int datatype = 16;
        int bitpix = 32;
        long[] dim = {3, 4, 3, 2, 1, 1, 1, 1};
        double[] pixdim = {1, 1, 1, 1, 0, 0, 0, 0};
        long voxOffset = -1;
        double slope;
        double inter;
        double toffset;
        int qform;
        int sform;
        double[] quat = new double[6];
        double[] srow = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
        String magic;

        Nii dims(long... d) {
            dim = new long[] {d.length, 1, 1, 1, 1, 1, 1, 1};
            System.arraycopy(d, 0, dim, 1, d.length);
            return this;
        }

        int headerSize() {
            return version == 1 ? 348 : 540;
        }

        long offset() {
            if (voxOffset >= 0) {
                return voxOffset;
            }
            boolean pair = magic != null && magic.startsWith("ni");
            return pair ? 0 : version == 1 ? 352 : 544;
        }

        /** The header, padded to vox_offset for a single file. */
        byte[] header() {
            String m = magic != null ? magic : version == 1 ? "n+1" : "n+2";
            boolean pair = m.startsWith("ni");
            int len = pair ? headerSize() : (int) Math.max(headerSize(), offset());
            ByteBuffer b = ByteBuffer.allocate(len).order(order);
            b.putInt(0, headerSize());
            if (version == 1) {
                b.put(38, (byte) 'r');
                for (int i = 0; i < 8; i++) {
                    b.putShort(40 + 2 * i, (short) dim[i]);
                    b.putFloat(76 + 4 * i, (float) pixdim[i]);
                }
                b.putShort(70, (short) datatype);
                b.putShort(72, (short) bitpix);
                b.putFloat(108, offset());
                b.putFloat(112, (float) slope);
                b.putFloat(116, (float) inter);
                b.putFloat(136, (float) toffset);
                b.putShort(252, (short) qform);
                b.putShort(254, (short) sform);
                for (int i = 0; i < 6; i++) {
                    b.putFloat(256 + 4 * i, (float) quat[i]);
                }
                for (int i = 0; i < 12; i++) {
                    b.putFloat(280 + 4 * i, (float) srow[i]);
                }
                b.put(344, m.getBytes(StandardCharsets.US_ASCII));
            } else {
                byte[] mg = (m + "\0\r\n\032\n").getBytes(StandardCharsets.ISO_8859_1);
                b.put(4, mg);
                b.putShort(12, (short) datatype);
                b.putShort(14, (short) bitpix);
                for (int i = 0; i < 8; i++) {
                    b.putLong(16 + 8 * i, dim[i]);
                    b.putDouble(104 + 8 * i, pixdim[i]);
                }
                b.putLong(168, offset());
                b.putDouble(176, slope);
                b.putDouble(184, inter);
                b.putDouble(216, toffset);
                b.putInt(344, qform);
                b.putInt(348, sform);
                for (int i = 0; i < 6; i++) {
                    b.putDouble(352 + 8 * i, quat[i]);
                }
                for (int i = 0; i < 12; i++) {
                    b.putDouble(400 + 8 * i, srow[i]);
                }
            }
            return b.array();
        }

        byte[] file(byte[] data) {
            return concat(header(), data);
        }
    }

    static byte[] concat(byte[]... parts) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        for (byte[] p : parts) {
            out.writeBytes(p);
        }
        return out.toByteArray();
    }

    static byte[] gzip(byte[] b) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (GZIPOutputStream gz = new GZIPOutputStream(out)) {
            gz.write(b);
        }
        return out.toByteArray();
    }

    /** {@code values} as samples of NIfTI datatype {@code code}. */
    static byte[] samples(int code, ByteOrder order, double... values) {
        int bytes = switch (code) {
            case 2, 256 -> 1;
            case 4, 512 -> 2;
            case 8, 16, 768 -> 4;
            default -> 8;
        };
        ByteBuffer b = ByteBuffer.allocate(values.length * bytes).order(order);
        for (double v : values) {
            switch (code) {
                case 2, 256 -> b.put((byte) (long) v);
                case 4, 512 -> b.putShort((short) (long) v);
                case 8, 768 -> b.putInt((int) (long) v);
                case 16 -> b.putFloat((float) v);
                case 64 -> b.putDouble(v);
                case 1024 -> b.putLong((long) v);
                case 1280 -> b.putLong(v >= 0x1p63 ? (long) (v - 0x1p63) ^ Long.MIN_VALUE : (long) v);
                default -> throw new IllegalArgumentException("code " + code);
            }
        }
        return b.array();
    }

    static double[] ramp(int n, double start, double step) {
        double[] v = new double[n];
        for (int i = 0; i < n; i++) {
            v[i] = start + i * step;
        }
        return v;
    }

    static float[] floats(double[] v) {
        float[] f = new float[v.length];
        for (int i = 0; i < v.length; i++) {
            f[i] = (float) v[i];
        }
        return f;
    }

    private Path write(String name, byte[] content) throws IOException {
        Path p = tmp.resolve(name);
        Files.write(p, content);
        return p;
    }

    @Test
    void bigEndianNifti1ReadsTheSameAsLittleEndian() throws IOException {
        double[] vals = ramp(24, -3.5, 0.75);
        for (ByteOrder o : new ByteOrder[] {ByteOrder.BIG_ENDIAN, ByteOrder.LITTLE_ENDIAN}) {
            Nii h = new Nii();
            h.order = o;
            Path f = write("f-" + o + ".nii", h.file(samples(16, o, vals)));
            Dataset d = NiftiReader.open(f);
            assertEquals(DataType.FLOAT, d.fields().get(0).type());
            assertEquals("NIFTI", d.defaultField());
            assertArrayEquals(new int[] {4, 3, 2}, d.grid().dims());
            assertArrayEquals(floats(vals), d.read("NIFTI", 0, LoadProgress.NONE).values(), o.toString());
        }
    }

    @Test
    void readsCloseTheFileTheyOpenedPlainAndCompressed() throws IOException {
        double[] vals = ramp(24, 0, 1);
        Nii h = new Nii();
        Path plain = write("c.nii", h.file(samples(16, ByteOrder.LITTLE_ENDIAN, vals)));
        Path packed = write("c.nii.gz", gzip(h.file(samples(16, ByteOrder.LITTLE_ENDIAN, vals))));
        for (Path f : List.of(plain, packed)) {
            Dataset d = NiftiReader.open(f);
                        assertArrayEquals(floats(vals), d.read("NIFTI", 0, LoadProgress.NONE).values(), f.getFileName().toString());
            assertEquals(0, OpenFiles.under(tmp), f.getFileName() + ": closed again");
        }
    }

    @Test
    void nifti2WithSformAndInt16() throws IOException {
        Nii h = new Nii();
        h.version = 2;
        h.datatype = 4;
        h.dims(5, 2, 3);
        h.pixdim = new double[] {1, 9, 9, 9, 0, 0, 0, 0};
        h.sform = 1;
        h.srow = new double[] {0.5, 0, 0, -10, 0, 0.25, 0, 20, 0, 0, 2, 30.125};
        double[] vals = ramp(30, -15, 1);
        Path f = write("two.nii", h.file(samples(4, ByteOrder.LITTLE_ENDIAN, vals)));
        assertTrue(NiftiReader.looksLikeNifti(Files.readAllBytes(f)));
        Dataset d = NiftiReader.open(f);
        assertEquals(DataType.SHORT, d.fields().get(0).type());
        assertArrayEquals(new double[] {0.5, 0.25, 2}, d.grid().spacing(), 1e-12, "spacing from the sform, not pixdim");
        assertArrayEquals(new double[] {-10, 20, 30.125}, d.grid().origin(), 1e-12);
        assertTrue(d.grid().isAxisAligned());
        assertArrayEquals(floats(vals), d.read("NIFTI", 0, LoadProgress.NONE).values());
    }

    @Test
    void nifti2BigEndianWithLargeVoxOffsetSkipsTheExtension() throws IOException {
        Nii h = new Nii();
        h.version = 2;
        h.order = ByteOrder.BIG_ENDIAN;
        h.datatype = 64;
        h.voxOffset = 1000;
        double[] vals = ramp(24, 1e-3, 1e5);
        Path f = write("two-be.nii", h.file(samples(64, ByteOrder.BIG_ENDIAN, vals)));
        assertArrayEquals(floats(vals), NiftiReader.open(f).read("NIFTI", 0, LoadProgress.NONE).values());
    }

    @Test
    void hdrImgPairOpensFromEitherFileAndGzipped() throws IOException {
        Nii h = new Nii();
        h.magic = "ni1";
        h.datatype = 512;
        double[] vals = ramp(24, 60000, 200);
        byte[] data = samples(512, ByteOrder.LITTLE_ENDIAN, vals);
        Path hdr = write("pair.hdr", h.header());
        Path img = write("pair.img", data);
        for (Path p : new Path[] {hdr, img}) {
            Dataset d = NiftiReader.open(p);
            assertEquals(DataType.USHORT, d.fields().get(0).type());
            assertArrayEquals(floats(vals), d.read("NIFTI", 0, LoadProgress.NONE).values(), p.toString());
        }
        Path hdrGz = write("gzpair.hdr.gz", gzip(h.header()));
        write("gzpair.img.gz", gzip(data));
        assertArrayEquals(floats(vals), NiftiReader.open(hdrGz).read("NIFTI", 0, LoadProgress.NONE).values());
    }

    @Test
    void fourDHasStepsTimesAndReadsOneStep() throws IOException {
        Nii h = new Nii();
        h.dims(4, 3, 2, 3);
        h.pixdim = new double[] {1, 1, 1, 1, 0.5, 0, 0, 0};
        h.toffset = 2;
        double[] vals = ramp(72, 0, 1);
        Path f = write("t.nii.gz", gzip(h.file(samples(16, ByteOrder.LITTLE_ENDIAN, vals))));
        Dataset d = NiftiReader.open(f);
        assertEquals(3, d.steps());
        assertArrayEquals(new double[] {2, 2.5, 3}, d.times(), 1e-12);
        Volume step2 = d.read("NIFTI", 2, LoadProgress.NONE);
        assertArrayEquals(floats(Arrays.copyOfRange(vals, 48, 72)), step2.values());
        assertArrayEquals(floats(Arrays.copyOfRange(vals, 24, 48)), d.read("NIFTI", 1, LoadProgress.NONE).values());
        FileFormatException e = assertThrows(FileFormatException.class, () -> d.read("NIFTI", 3, LoadProgress.NONE));
        assertTrue(e.getMessage().contains("3 time steps, not step 3"), e.getMessage());

        h.pixdim[4] = 0;
        Path g = write("t0.nii", h.file(samples(16, ByteOrder.LITTLE_ENDIAN, vals)));
        Dataset d0 = NiftiReader.open(g);
        assertArrayEquals(new double[] {0, 1, 2}, d0.times(), "no time step given: the index");
        assertArrayEquals(floats(Arrays.copyOfRange(vals, 48, 72)), d0.read("NIFTI", 2, LoadProgress.NONE).values());
    }

    @Test
    void sclSlopeAndInterMakeAFloatField() throws IOException {
        double[] raw = ramp(24, -12, 1);
        Nii h = new Nii();
        h.datatype = 4;
        h.slope = 2.5;
        h.inter = -1;
        Dataset d = NiftiReader.open(write("s.nii", h.file(samples(4, ByteOrder.LITTLE_ENDIAN, raw))));
        assertEquals(DataType.FLOAT, d.fields().get(0).type());
        Volume v = d.read("NIFTI", 0, LoadProgress.NONE);
        assertEquals(DataType.FLOAT, v.type());
        for (int i = 0; i < raw.length; i++) {
            assertEquals(2.5 * raw[i] - 1, v.values()[i], 1e-6);
        }
        // (1, 0) and a zero slope leave the samples and their type alone
        for (double[] si : new double[][] {{1, 0}, {0, 7}}) {
            h.slope = si[0];
            h.inter = si[1];
            Dataset u = NiftiReader.open(write("u" + si[0] + ".nii", h.file(samples(4, ByteOrder.LITTLE_ENDIAN, raw))));
            assertEquals(DataType.SHORT, u.fields().get(0).type());
            assertArrayEquals(floats(raw), u.read("NIFTI", 0, LoadProgress.NONE).values());
        }
    }

    /** v rotated by the unit quaternion (a, u): v + 2a (u x v) + 2 u x (u x v), a path apart from the matrix form. */
    private static double[] rotate(double a, double[] u, double[] v) {
        double[] uv = cross(u, v);
        double[] uuv = cross(u, uv);
        return new double[] {v[0] + 2 * a * uv[0] + 2 * uuv[0], v[1] + 2 * a * uv[1] + 2 * uuv[1], v[2] + 2 * a * uv[2] + 2 * uuv[2]};
    }

    private static double[] cross(double[] x, double[] y) {
        return new double[] {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
    }

    @Test
    void aHalfTurnQuaternionIsNormalisedAsNiftiDoesAndScaledBySpacingAndQfac() {
        double[] s = {2, 3, 4};
        // 180 degrees about x: (b, c, d) = (1, 0, 0), a = 0
        assertArrayEquals(new double[] {2, 0, 0, 0, -3, 0, 0, 0, -4}, NiftiReader.qformLinear(1, 0, 0, 1, s), 1e-12);
        // 180 degrees about (0.6, 0.8, 0): R = 2uu^T - I; each column scaled by its spacing; qfac -1 flips the third
        double[] r = NiftiReader.qformLinear(0.6, 0.8, 0, -1, s);
        assertArrayEquals(new double[] {-0.28 * 2, 0.96 * 3, 0, 0.96 * 2, 0.28 * 3, 0, 0, 0, 1 * 4}, r, 1e-12);
        // just short of a unit vector (1 - |u|^2 = 1e-8, under the 1e-7 threshold): normalised, a = 0
        double b = Math.sqrt(1 - 1e-8);
        assertArrayEquals(NiftiReader.qformLinear(1, 0, 0, 1, s), NiftiReader.qformLinear(b, 0, 0, 1, s), 1e-12);
        // above the threshold a is kept: a quarter turn about z, b = c = 0, d = sin 45 deg, a = cos 45 deg
        double h = Math.sqrt(0.5);
        assertArrayEquals(new double[] {0, -3, 0, 2, 0, 0, 0, 0, 4}, NiftiReader.qformLinear(0, 0, h, 1, s), 1e-12);
    }

    @Test
    void qformWithQfacMinusOneAndARotation() throws IOException {
        double[][] quats = {{0, 0, Math.sqrt(0.5)}, {0.1, 0.2, 0.3}, {0.5, -0.5, 0.5}};
        for (double qfac : new double[] {-1, 0, 1}) {
            for (double[] q : quats) {
                Nii h = new Nii();
                h.qform = 1;
                h.pixdim = new double[] {qfac, 2, 3, 4, 0, 0, 0, 0};
                h.quat = new double[] {q[0], q[1], q[2], 7, -8, 9.5};
                Dataset d = NiftiReader.open(write("q.nii", h.file(samples(16, ByteOrder.LITTLE_ENDIAN, ramp(24, 0, 1)))));
                Grid g = d.grid();
                // the header stores floats: rebuild a from the stored b, c, d as the reader must
                double[] u = {(float) q[0], (float) q[1], (float) q[2]};
                double a = Math.sqrt(1 - u[0] * u[0] - u[1] * u[1] - u[2] * u[2]);
                assertArrayEquals(new double[] {2, 3, 4}, g.spacing(), 1e-6);
                assertArrayEquals(new double[] {7, -8, 9.5}, g.origin(), 1e-6);
                double[] dir = g.direction();
                for (int axis = 0; axis < 3; axis++) {
                    double[] e = new double[3];
                    e[axis] = 1;
                    double[] col = rotate(a, u, e);
                    double sign = axis == 2 && qfac < 0 ? -1 : 1;
                    for (int r = 0; r < 3; r++) {
                        assertEquals(sign * col[r], dir[3 * r + axis], 1e-6, "qfac " + qfac + " quat " + Arrays.toString(q) + " axis " + axis);
                    }
                }
            }
        }
        // 90 degrees about z with qfac -1, by hand: i -> +y, j -> -x, k -> -z
        Nii h = new Nii();
        h.qform = 1;
        h.pixdim = new double[] {-1, 1, 1, 1, 0, 0, 0, 0};
        h.quat = new double[] {0, 0, Math.sqrt(0.5), 0, 0, 0};
        Grid g = NiftiReader.open(write("q90.nii", h.file(samples(16, ByteOrder.LITTLE_ENDIAN, ramp(24, 0, 1))))).grid();
        assertArrayEquals(new double[] {0, -1, 0, 1, 0, 0, 0, 0, -1}, g.direction(), 1e-6);
    }

    @Test
    void sformWinsOverQformAndMayFlipAndPermuteAxes() throws IOException {
        Nii h = new Nii();
        h.qform = 1;
        h.quat = new double[] {0, 0, Math.sqrt(0.5), 100, 100, 100};
        h.sform = 2;
        // x = -2 j + 10, y = 3 k - 5, z = 1.5 i + 7
        h.srow = new double[] {0, -2, 0, 10, 0, 0, 3, -5, 1.5, 0, 0, 7};
        Grid g = NiftiReader.open(write("perm.nii", h.file(samples(16, ByteOrder.LITTLE_ENDIAN, ramp(24, 0, 1))))).grid();
        assertArrayEquals(new double[] {1.5, 2, 3}, g.spacing(), 1e-12);
        assertArrayEquals(new double[] {10, -5, 7}, g.origin(), 1e-12);
        assertArrayEquals(new double[] {0, -1, 0, 0, 0, 1, 1, 0, 0}, g.direction(), 1e-12);
        assertArrayEquals(new double[] {10 - 4, -5 + 9, 7 + 1.5}, g.worldFromVoxel(1, 2, 3), 1e-12);
    }

    @Test
    void noSformNoQformUsesPixdim() throws IOException {
        Nii h = new Nii();
        h.pixdim = new double[] {1, 0.5, 0, 3, 0, 0, 0, 0};
        h.quat = new double[] {0, 0, Math.sqrt(0.5), 100, 100, 100};
        Grid g = NiftiReader.open(write("plain.nii", h.file(samples(16, ByteOrder.LITTLE_ENDIAN, ramp(24, 0, 1))))).grid();
        assertArrayEquals(new double[] {0.5, 1, 3}, g.spacing(), 1e-12, "a pixdim of 0 counts as 1, as nifti1_io has it");
        assertArrayEquals(new double[] {0, 0, 0}, g.origin());
        assertTrue(g.isAxisAligned());
    }

    @Test
    void everyScalarDatatype() throws IOException {
        Object[][] cases = {
            {2, DataType.BYTE, new double[] {0, 1, 127, 128, 255, 7}},
            {256, DataType.CHAR, new double[] {-128, -1, 0, 1, 127, 5}},
            {4, DataType.SHORT, new double[] {-32768, -1, 0, 1, 32767, 300}},
            {512, DataType.USHORT, new double[] {0, 1, 32768, 65535, 40000, 2}},
            {8, DataType.INT, new double[] {-2147483648.0, -1, 0, 1, 16777216, 1 << 30}},
            {768, DataType.UINT, new double[] {0, 1, 2147483648.0, 4294967040.0, 3e9, 5}},
            {1024, DataType.LONG, new double[] {-0x1p62, -1, 0, 1, 0x1p40, 12}},
            {1280, DataType.ULONG, new double[] {0, 1, 0x1p63, 0x1p64 - 0x1p40, 0x1p40, 3}},
            {16, DataType.FLOAT, new double[] {-1.5, 0, 0.25, 3e38, -3e-38, 1}},
            {64, DataType.DOUBLE, new double[] {-1.5, 0, 0.25, 1e30, 1e-30, 1}},
        };
        for (Object[] c : cases) {
            int code = (int) c[0];
            double[] vals = (double[]) c[2];
            for (ByteOrder o : new ByteOrder[] {ByteOrder.BIG_ENDIAN, ByteOrder.LITTLE_ENDIAN}) {
                Nii h = new Nii();
                h.datatype = code;
                h.order = o;
                h.dims(3, 2, 1);
                Dataset d = NiftiReader.open(write("dt" + code + o + ".nii", h.file(samples(code, o, vals))));
                assertEquals(c[1], d.fields().get(0).type(), "datatype " + code);
                assertArrayEquals(floats(vals), d.read("NIFTI", 0, LoadProgress.NONE).values(), "datatype " + code + " " + o);
            }
        }
    }

    @Test
    void fifthDimensionIsComponentsStoredOneVolumeAfterAnother() throws IOException {
        Nii h = new Nii();
        h.dims(2, 2, 1, 1, 3);
        // component c of voxel i is 10 c + i
        double[] vals = {0, 1, 2, 3, 10, 11, 12, 13, 20, 21, 22, 23};
        Dataset d = NiftiReader.open(write("vec.nii", h.file(samples(16, ByteOrder.LITTLE_ENDIAN, vals))));
        assertEquals(List.of("NIFTI:0", "NIFTI:1", "NIFTI:2", "NIFTI:magnitude"), d.fields().stream().map(FieldInfo::name).toList());
        assertEquals(1, d.steps());
        assertArrayEquals(new float[] {10, 11, 12, 13}, d.read("NIFTI:1", 0, LoadProgress.NONE).values());
        float[] m = d.read("NIFTI:magnitude", 0, LoadProgress.NONE).values();
        for (int i = 0; i < 4; i++) {
            assertEquals(Math.sqrt(i * i + (10 + i) * (10 + i) + (20 + i) * (20 + i)), m[i], 1e-4);
        }
    }

    @Test
    void looksLikeNiftiChecksSizeAndMagicInBothOrders() throws IOException {
        for (ByteOrder o : new ByteOrder[] {ByteOrder.BIG_ENDIAN, ByteOrder.LITTLE_ENDIAN}) {
            for (int version : new int[] {1, 2}) {
                for (String m : version == 1 ? new String[] {"n+1", "ni1"} : new String[] {"n+2", "ni2"}) {
                    Nii h = new Nii();
                    h.order = o;
                    h.version = version;
                    h.magic = m;
                    assertTrue(NiftiReader.looksLikeNifti(h.header()), o + " " + m);
                }
            }
        }
        Nii h = new Nii();
        byte[] gz = gzip(h.file(samples(16, ByteOrder.LITTLE_ENDIAN, ramp(24, 0, 1))));
        assertTrue(NiftiReader.looksLikeNifti(Arrays.copyOf(gz, Math.min(gz.length, 512))), "the first 512 bytes of a .nii.gz");
        byte[] analyze = h.header();
        analyze[344] = 0;
        assertFalse(NiftiReader.looksLikeNifti(analyze), "sizeof_hdr 348 without the magic");
        assertFalse(NiftiReader.looksLikeNifti("# AVS field file\nndim=3\n".getBytes(StandardCharsets.US_ASCII)));
        assertFalse(NiftiReader.looksLikeNifti(new byte[0]));
    }

    // ---- faults: one FileFormatException naming the file and what is wrong ----

    @Test
    void stepsAndComponentsOfAGzipFileAreFoundWhereverTheyStart() throws IOException {
        // 2 x 2 x 1 voxels, 2 steps, 3 components: volume (c, t) = c * 2 + t holds 100 c + 10 t + i
        Nii h = new Nii();
        h.dims(2, 2, 1, 2, 3);
        double[] vals = new double[24];
        for (int c = 0; c < 3; c++) {
            for (int t = 0; t < 2; t++) {
                for (int i = 0; i < 4; i++) {
                    vals[(c * 2 + t) * 4 + i] = 100 * c + 10 * t + i;
                }
            }
        }
        for (String name : new String[] {"st.nii", "st.nii.gz"}) {
            byte[] file = h.file(samples(16, ByteOrder.LITTLE_ENDIAN, vals));
            Dataset d = NiftiReader.open(write(name, name.endsWith(".gz") ? gzip(file) : file));
            assertEquals(2, d.steps());
            assertArrayEquals(new float[] {210, 211, 212, 213}, d.read("NIFTI:2", 1, LoadProgress.NONE).values(), name);
            assertArrayEquals(new float[] {100, 101, 102, 103}, d.read("NIFTI:1", 0, LoadProgress.NONE).values(), name);
            float[] m = d.read("NIFTI:magnitude", 1, LoadProgress.NONE).values();
            for (int i = 0; i < 4; i++) {
                double a = 10 + i;
                assertEquals(Math.sqrt(a * a + (a + 100) * (a + 100) + (a + 200) * (a + 200)), m[i], 1e-3, name + " magnitude " + i);
            }
        }
    }

    @Test
    void truncatedDataDescribeTheVolumeWithItsStepsAndComponents() throws IOException {
        Nii h = new Nii();
        h.dims(2, 2, 1, 2, 3);
        assertHas(fault(write("short5d.nii", h.file(new byte[40]))), "2 x 2 x 1 float x 2 steps x 3 components need 96 bytes");
        Nii plain = new Nii();
        plain.dims(2, 2, 1);
        String m = fault(write("short3d.nii", plain.file(new byte[8])));
        assertHas(m, "2 x 2 x 1 float need 16 bytes");
    }

    @Test
    void aQformOrSformMakesTheFileOriented() throws IOException {
        double[] vals = ramp(24, 0, 1);
        Nii none = new Nii();
        assertEquals(null, NiftiReader.open(write("none.nii", none.file(samples(16, ByteOrder.LITTLE_ENDIAN, vals)))).anatomicalFrame());
        Nii q = new Nii();
        q.qform = 1;
        q.quat = new double[] {0, 0, 0, 1, 2, 3};
        assertEquals("RAS", NiftiReader.open(write("q.nii", q.file(samples(16, ByteOrder.LITTLE_ENDIAN, vals)))).anatomicalFrame());
        Nii sf = new Nii();
        sf.sform = 1;
        assertEquals("RAS", NiftiReader.open(write("s.nii", sf.file(samples(16, ByteOrder.LITTLE_ENDIAN, vals)))).anatomicalFrame());
    }

    @Test
    void aBadSformOrQformIsNamed() throws IOException {
        Nii sf = new Nii();
        sf.sform = 1;
        sf.srow = new double[12];
        assertTrue(fault(write("bad-s.nii", sf.file(new byte[96]))).contains(": sform: "), "sform named");
        Nii q = new Nii();
        q.qform = 1;
        q.quat = new double[] {0, 0, 0, Double.NaN, 0, 0};
        assertTrue(fault(write("bad-q.nii", q.file(new byte[96]))).contains(": qform: "), "qform named");
    }

    @Test
    void dimZeroRunsFromOneToSeven() throws IOException {
        Nii seven = new Nii();
        seven.dims(4, 3, 2, 1, 1, 1, 1);
        assertEquals(7, seven.dim[0]);
        Dataset d = NiftiReader.open(write("seven.nii", seven.file(samples(16, ByteOrder.LITTLE_ENDIAN, ramp(24, 0, 1)))));
        assertArrayEquals(new int[] {4, 3, 2}, d.grid().dims());
        Nii eight = new Nii();
        eight.dim = new long[] {8, 4, 3, 2, 1, 1, 1, 1};
        assertHas(fault(write("eight.nii", eight.file(new byte[96]))), "dim[0] = 8 is out of range (1 to 7)");
        Nii zero = new Nii();
        zero.dim = new long[] {0, 4, 3, 2, 1, 1, 1, 1};
        assertHas(fault(write("zero0.nii", zero.file(new byte[96]))), "dim[0] = 0 is out of range (1 to 7)");
        Nii one = new Nii();
        one.dim = new long[] {1, 24, 1, 1, 1, 1, 1, 1};
        // a 1D image opens as a line of voxels, which the command line and the window say has nothing to draw
        Dataset line = NiftiReader.open(write("one.nii", one.file(new byte[96])));
        assertArrayEquals(new int[] {24, 1, 1}, line.grid().dims());
    }

    @Test
    void niftiTwoReadsItsOwnSpacingAndQuaternionFields() throws IOException {
        double[] vals = ramp(24, 0, 1);
        Grid[] grids = new Grid[2];
        for (int version = 1; version <= 2; version++) {
            Nii h = new Nii();
            h.version = version;
            h.pixdim = new double[] {-1, 0.5, 2, 3, 1, 0, 0, 0};
            h.qform = 1;
            h.quat = new double[] {0, 0, Math.sqrt(0.5), 10, 20, 30};
            grids[version - 1] = NiftiReader.open(write("v" + version + ".nii", h.file(samples(16, ByteOrder.LITTLE_ENDIAN, vals)))).grid();
            assertArrayEquals(new double[] {0.5, 2, 3}, grids[version - 1].spacing(), 1e-6, "NIfTI-" + version);
            assertArrayEquals(new double[] {10, 20, 30}, grids[version - 1].origin(), 1e-6, "NIfTI-" + version);
        }
        assertArrayEquals(grids[0].direction(), grids[1].direction(), 1e-6, "the same turn from both versions' fields");
    }

    private static String fault(Path f) {
        FileFormatException e = assertThrows(FileFormatException.class, () -> NiftiReader.open(f).read("NIFTI", 0, LoadProgress.NONE));
        assertTrue(e.getMessage().contains(f.getFileName().toString()), e.getMessage());
        assertFalse(e.getMessage().contains("\n"), e.getMessage());
        return e.getMessage();
    }

    private static void assertHas(String message, String... parts) {
        for (String p : parts) {
            assertTrue(message.contains(p), "'" + message + "' should contain '" + p + "'");
        }
    }

    @Test
    void notNifti() throws IOException {
        assertHas(fault(write("text.nii", "hello, this is not a header".getBytes(StandardCharsets.US_ASCII))), "not a NIfTI file", "not 348 or 540");
        Nii h = new Nii();
        byte[] analyze = h.file(samples(16, ByteOrder.LITTLE_ENDIAN, ramp(24, 0, 1)));
        analyze[344] = 0;
        assertHas(fault(write("analyze.hdr", analyze)), "not a NIfTI file", "Analyze");
        assertHas(fault(write("empty.nii", new byte[0])), "too short");
    }

    @Test
    void truncatedHeaderAndData() throws IOException {
        Nii h = new Nii();
        byte[] whole = h.file(samples(16, ByteOrder.LITTLE_ENDIAN, ramp(24, 0, 1)));
        assertHas(fault(write("short-header.nii", Arrays.copyOf(whole, 200))), "truncated header", "348", "found 200");
        assertHas(fault(write("short-data.nii", Arrays.copyOf(whole, 352 + 50))), "truncated data", "need 96 bytes", "found 50");
        assertHas(fault(write("short-data.nii.gz", gzip(Arrays.copyOf(whole, 352 + 50)))), "truncated data", "need 96 bytes", "found 50");
        // a gzip stream cut short (no trailer, last block incomplete) is truncated data too, not a crash
        byte[] gz = gzip(h.file(samples(16, ByteOrder.LITTLE_ENDIAN, ramp(24, 0, 1))));
        String m = fault(write("cut.nii.gz", Arrays.copyOf(gz, gz.length - 12)));
        assertTrue(m.contains("truncated") || m.contains("corrupt gzip"), m);
    }

    @Test
    void corruptGzipStream() throws IOException {
        Nii h = new Nii();
        h.dims(32, 32, 32);
        double[] vals = new double[32 * 32 * 32];
        Random r = new Random(1);
        for (int i = 0; i < vals.length; i++) {
            vals[i] = r.nextInt(50);
        }
        byte[] gz = gzip(h.file(samples(16, ByteOrder.LITTLE_ENDIAN, vals)));
        byte[] junk = new byte[gz.length - 300];
        r.nextBytes(junk);
        System.arraycopy(junk, 0, gz, 300, junk.length);
        assertHas(fault(write("corrupt.nii.gz", gz)), "corrupt gzip data");
    }

    @Test
    void dimsThatOverflowOrExceedTheHeap() throws IOException {
        Nii h = new Nii();
        h.dims(30000, 30000, 30000);
        assertHas(fault(write("huge.nii", h.header())), "30000 x 30000 x 30000", "more voxels than a volume can hold");
        // NIfTI-2 in gzip (so the file's size cannot give it away first): 2e9 voxels fit an array but not a 3 GB heap
        Nii h2 = new Nii();
        h2.version = 2;
        h2.dims(2000, 2000, 500);
        assertHas(fault(write("big.nii.gz", gzip(h2.header()))), "2000 x 2000 x 500 voxels needs", "raise -Xmx");
        Nii h3 = new Nii();
        h3.dims(4, 3, 0);
        assertHas(fault(write("zero.nii", h3.header())), "must each be positive");
    }

    @Test
    void unsupportedDatatypesAndDimensionsAndATwoDImageAsASheet() throws IOException {
        Nii h = new Nii();
        h.datatype = 128;
        assertHas(fault(write("rgb.nii", h.file(new byte[72]))), "datatype 128 (RGB24) is not supported");
        h.datatype = 32;
        assertHas(fault(write("complex.nii", h.file(new byte[192]))), "complex64");
        h.datatype = 3;
        assertHas(fault(write("odd.nii", h.file(new byte[192]))), "datatype 3 (not a NIfTI datatype)");
        // a 2D image opens as a sheet one voxel thick (the README: a sheet draws as a plane)
        Nii flat = new Nii();
        flat.dims(4, 3);
        Dataset sheet = NiftiReader.open(write("flat.nii", flat.file(new byte[48])));
        assertArrayEquals(new int[] {4, 3, 1}, sheet.read(sheet.fields().get(0).name(), 0, LoadProgress.NONE).dims());
        // with an sform whose third column is zero (a 2D image has no third axis to place): the sheet where the sform puts
        // it, its third axis the normal of the other two (x turned to world y, y to world -x: the normal +z), pixdim[3] long
        Nii placed = new Nii();
        placed.dims(4, 3);
        placed.sform = 1;
        placed.pixdim = new double[] {1, 0.5, 0.5, 2, 0, 0, 0, 0};
        placed.srow = new double[] {0, -0.5, 0, 10, 0.5, 0, 0, 20, 0, 0, 0, 30};
        Grid g = NiftiReader.open(write("placed.nii", placed.file(new byte[48]))).grid();
        assertArrayEquals(new double[] {10, 20, 30}, g.worldFromVoxel(0, 0, 0), 1e-12);
        assertArrayEquals(new double[] {10, 21.5, 30}, g.worldFromVoxel(3, 0, 0), 1e-12);
        assertArrayEquals(new double[] {9, 20, 30}, g.worldFromVoxel(0, 2, 0), 1e-12);
        assertArrayEquals(new double[] {10, 20, 32}, g.worldFromVoxel(0, 0, 1), 1e-12);
        Nii six = new Nii();
        six.dims(2, 2, 1, 1, 1, 2);
        assertHas(fault(write("six.nii", six.file(new byte[64]))), "dim[6] = 2");
    }

    @Test
    void missingDataOrHeaderFile() throws IOException {
        Nii h = new Nii();
        h.magic = "ni1";
        assertHas(fault(write("alone.hdr", h.header())), "missing data file", "alone.img");
        assertHas(fault(write("orphan.img", new byte[96])), "missing header file", "orphan.hdr");
        // a folder where the data file should be is said to be one, not to be missing
        Files.createDirectory(tmp.resolve("folder.img"));
        assertHas(fault(write("folder.hdr", h.header())), "the data file folder.img is a folder");
    }

    @Test
    void wrongFieldIsRefused() throws IOException {
        Nii h = new Nii();
        Dataset d = NiftiReader.open(write("f.nii", h.file(samples(16, ByteOrder.LITTLE_ENDIAN, ramp(24, 0, 1)))));
        FileFormatException e = assertThrows(FileFormatException.class, () -> d.read("density", 0, LoadProgress.NONE));
        assertHas(e.getMessage(), "f.nii", "no field 'density'", "NIFTI");
    }

    /** Mangled headers and cut files give a FileFormatException or a volume, never another exception. */
    @Test
    void mangledFilesFailOnlyWithFileFormatException() throws IOException {
        Nii h = new Nii();
        h.qform = 1;
        h.sform = 1;
        byte[] whole = h.file(samples(16, ByteOrder.LITTLE_ENDIAN, ramp(24, 0, 1)));
        Random r = new Random(7);
        for (int trial = 0; trial < 300; trial++) {
            byte[] b = whole.clone();
            for (int k = 0; k < 1 + r.nextInt(4); k++) {
                b[r.nextInt(348)] = (byte) r.nextInt(256);
            }
            if (trial % 3 == 0) {
                b = Arrays.copyOf(b, r.nextInt(b.length + 1));
            }
            Path f = write("m.nii" + (trial % 2 == 0 ? ".gz" : ""), trial % 2 == 0 ? gzip(b) : b);
            try {
                Dataset d = NiftiReader.open(f);
                for (FieldInfo fi : d.fields()) {
                    d.read(fi.name(), d.steps() - 1, LoadProgress.NONE);
                }
            } catch (FileFormatException e) {
                assertTrue(e.getMessage().startsWith(f.toString()), e.getMessage());
            }
        }
    }

    // ---- limits met exactly and the messages at them

    @Test
    void headersTooShortOrWithoutTheMagicAreNamedForWhatTheyAre() throws IOException {
        // four bytes are enough to read sizeof_hdr; three are not
        Path four = write("four.nii", ByteBuffer.allocate(4).order(ByteOrder.LITTLE_ENDIAN).putInt(348).array());
        assertEquals(four + ": truncated header: sizeof_hdr says 348 bytes, found 4", fault(four));
        Path three = write("three.nii", new byte[] {92, 1, 0});
        assertEquals(three + ": not a NIfTI file: 3 bytes, too short for a header", fault(three));
        // a whole NIfTI-1 header, exactly 348 bytes, without its magic
        Nii one = new Nii();
        one.magic = "ni1";
        byte[] h1 = one.header();
        h1[344] = 'x';
        Path analyze = write("exact.hdr", h1);
        assertEquals(analyze + ": not a NIfTI file: sizeof_hdr is 348 but the magic is not n+1 or ni1 (an Analyze 7.5 header, which is not supported)",
                fault(analyze));
        // NIfTI-2: cut short of 540 bytes, and exactly 540 without its magic
        Nii two = new Nii();
        two.version = 2;
        two.magic = "ni2";
        byte[] h2 = two.header();
        h2[4] = 'x';
        Path cut = write("cut2.hdr", Arrays.copyOf(h2, 300));
        assertEquals(cut + ": truncated header: sizeof_hdr says 540 bytes, found 300", fault(cut));
        // cut short with its magic intact: recognised as NIfTI-2 from its first bytes, and still too short to parse
        Path cutWithMagic = write("cut2.nii", Arrays.copyOf(two.header(), 300));
        assertEquals(cutWithMagic + ": truncated header: sizeof_hdr says 540 bytes, found 300", fault(cutWithMagic));
        Path noMagic = write("exact2.hdr", h2);
        assertEquals(noMagic + ": not a NIfTI file: sizeof_hdr is 540 but the magic is not n+2 or ni2", fault(noMagic));
    }

    @Test
    void aVoxOffsetInsideTheHeaderNamesTheVersionsMinimum() throws IOException {
        Nii one = new Nii();
        one.voxOffset = 100;
        Path f1 = write("in1.nii", concat(one.header(), new byte[400]));
        assertEquals(f1 + ": vox_offset 100 points into the header (a single-file NIfTI-1 needs at least 352)", fault(f1));
        Nii two = new Nii();
        two.version = 2;
        two.voxOffset = 543;
        Path f2 = write("in2.nii", concat(two.header(), new byte[400]));
        assertEquals(f2 + ": vox_offset 543 points into the header (a single-file NIfTI-2 needs at least 544)", fault(f2));
    }

    @Test
    void voxOffsetsBelowTwoToTheFiftyAreOffsets() throws IOException {
        // the largest float below 2^50 is an offset (past the end of this image file); 2^50 is not
        Nii h = new Nii();
        h.magic = "ni1";
        h.voxOffset = (1L << 50) - (1L << 26);
        Path below = write("below.hdr", h.header());
        write("below.img", new byte[96]);
        FileFormatException e = assertThrows(FileFormatException.class, () -> NiftiReader.open(below));
        assertEquals(tmp.resolve("below.img") + ": truncated data: 4 x 3 x 2 float need 96 bytes from offset 1125899839733760, found 0",
                e.getMessage());
        h.voxOffset = 1L << 50;
        Path at = write("at.hdr", h.header());
        write("at.img", new byte[96]);
        assertEquals(at + ": vox_offset 1.125899906842624E15 is not a byte offset", fault(at));
    }

    @Test
    void spaceDimensionsPastTheLargestIntAreTooLargeOnEveryAxis() throws IOException {
        for (int axis = 1; axis <= 3; axis++) {
            long[] d = {1, 1, 1};
            d[axis - 1] = Integer.MAX_VALUE;
            Nii h = new Nii();
            h.version = 2;
            h.dims(d);
            Path most = write("most" + axis + ".nii", h.header());
            String dims = d[0] + " x " + d[1] + " x " + d[2];
            assertEquals(most + ": dims " + dims + " give more voxels than a volume can hold (at most 2147483639)", fault(most));
            d[axis - 1] = Integer.MAX_VALUE + 1L;
            h.dims(d);
            Path over = write("over" + axis + ".nii", h.header());
            assertEquals(over + ": dim[" + axis + "] = 2147483648 is too large", fault(over));
        }
    }

    @Test
    void stepsAndComponentsUpToTheirLimits() throws IOException {
        // as many as allowed is only short of data; one more is refused for itself
        Nii steps = new Nii();
        steps.version = 2;
        steps.dims(2, 2, 1, NiftiReader.MAX_STEPS);
        assertHas(fault(write("steps.nii", steps.file(new byte[16]))), "truncated data", "1048576 steps");
        steps.dims(2, 2, 1, NiftiReader.MAX_STEPS + 1);
        Path tooMany = write("steps2.nii", steps.file(new byte[16]));
        assertEquals(tooMany + ": dim[4] = 1048577 time steps is out of range (1 to 1048576)", fault(tooMany));
        Nii comps = new Nii();
        comps.version = 2;
        comps.dims(2, 2, 1, 1, NiftiReader.MAX_COMPONENTS);
        assertHas(fault(write("comps.nii", comps.file(new byte[16]))), "truncated data", "1024 components");
        comps.dims(2, 2, 1, 1, NiftiReader.MAX_COMPONENTS + 1);
        Path tooWide = write("comps2.nii", comps.file(new byte[16]));
        assertEquals(tooWide + ": dim[5] = 1025 components is out of range (1 to 1024)", fault(tooWide));
    }

    @Test
    void aGzippedStepThatStartsPastTheDataSaysWhereTheyEnd() throws IOException {
        // 2 x 2 x 1 floats (16 bytes a volume), 2 steps, 2 components; the data hold one volume
        Nii h = new Nii();
        h.dims(2, 2, 1, 2, 2);
        Dataset d = NiftiReader.open(write("short.nii.gz", gzip(h.file(new byte[16]))));
        Path f = tmp.resolve("short.nii.gz");
        // component 1 of step 1 is volume 1 * 2 + 1 = 3, at 352 + 3 * 16
        FileFormatException e = assertThrows(FileFormatException.class, () -> d.read("NIFTI:1", 1, LoadProgress.NONE));
        assertEquals(f + ": truncated data: step 1 component 1 starts at byte 400, but the data end at byte 368", e.getMessage());
        Nii one = new Nii();
        one.dims(2, 2, 1, 3);
        Dataset d1 = NiftiReader.open(write("short1.nii.gz", gzip(one.file(new byte[16]))));
        e = assertThrows(FileFormatException.class, () -> d1.read("NIFTI", 2, LoadProgress.NONE));
        assertEquals(tmp.resolve("short1.nii.gz") + ": truncated data: step 2 starts at byte 384, but the data end at byte 368", e.getMessage());
    }

    @Test
    void theMagnitudeNeedsItsSumAndAComponentAtOnceAndIsRefusedForBoth() throws IOException {
        // two components of n voxels: the magnitude holds a sum and a component, 8 n bytes, more than the free heap
        System.gc();
        long n = Math.min(volvis.volume.MemoryBudget.available() / 6, Integer.MAX_VALUE - 8L);
        Nii h = new Nii();
        h.version = 2;
        h.dims(n, 1, 1, 1, 2);
        Path f = write("wide.nii.gz", gzip(h.header()));
        Dataset d = NiftiReader.open(f);
        FileFormatException e = assertThrows(FileFormatException.class, () -> d.read("NIFTI:magnitude", 0, LoadProgress.NONE));
        assertTrue(e.getMessage().startsWith(f + ": " + n + " x 1 x 1 voxels needs " + volvis.volume.MemoryBudget.formatBytes(8 * n) + " but"),
                e.getMessage());
    }

    @Test
    void aHalfTurnAboutAnyAxisIsNormalisedInAllThreeComponents() {
        double[] s = {2, 3, 4};
        // u = (0.48, 0.6, 0.64) is a unit vector; R = 2 u u^T - I, column j scaled by spacing j
        double[] u = {0.48, 0.6, 0.64};
        double[] expected = new double[9];
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                expected[3 * r + c] = (2 * u[r] * u[c] - (r == c ? 1 : 0)) * s[c];
            }
        }
        assertArrayEquals(expected, NiftiReader.qformLinear(u[0], u[1], u[2], 1, s), 1e-12);
        // just short of unit length (1 - |u|^2 = 1e-8): each of b, c and d is scaled up to it
        double k = Math.sqrt(1 - 1e-8);
        assertArrayEquals(expected, NiftiReader.qformLinear(k * u[0], k * u[1], k * u[2], 1, s), 1e-12);
    }

    @Test
    void aNameThatIsOnlyAnExtensionKeepsIt() throws IOException {
        // ".img" is a hidden file's whole name, not an extension: its header would be ".img.hdr"
        Nii h = new Nii();
        h.magic = "ni1";
        write(".hdr", h.header());
        Path img = write(".img", new byte[96]);
        assertEquals(img + ": missing header file: neither .img.hdr nor .img.hdr.gz is beside it", fault(img));
    }

    @Test
    void aGzipOfManySmallBlocksIsRecognisedFromItsFirstBytes() throws IOException {
        // flushed after every byte: each inflate call gives a few bytes, so the header comes in many reads
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (GZIPOutputStream gz = new GZIPOutputStream(out, true)) {
            for (byte b : new Nii().header()) {
                gz.write(b);
                gz.flush();
            }
        }
        assertTrue(NiftiReader.looksLikeNifti(out.toByteArray()));
    }

    @Test
    void theDatasetNamesTheFileItWasOpenedFrom() throws IOException {
        Path f = write("named.nii", new Nii().file(samples(16, ByteOrder.LITTLE_ENDIAN, ramp(24, 0, 1))));
        assertEquals(f, NiftiReader.open(f).file());
    }
}
