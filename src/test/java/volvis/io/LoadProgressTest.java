package volvis.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.TestData;
import volvis.volume.DataType;

/**
 * What every reader tells the load's progress bar: fractions from 0 to 1 that never fall, reaching 1 when the
 * field is read, and for reads made of parts (components read one volume after another, long text) values
 * in between.
 */
class LoadProgressTest {
    @TempDir
    Path tmp;

    /** The fractions reported, in order (readers may report from worker threads). */
    private static final class Recorder implements LoadProgress {
        final List<Double> seen = new ArrayList<>();

        @Override
        public synchronized void update(double fraction) {
            seen.add(fraction);
        }

        synchronized void check(String what, int partsAtLeast) {
            assertFalse(seen.isEmpty(), what + ": no progress reported");
            double last = 0;
            for (double f : seen) {
                assertTrue(f >= 0 && f <= 1, () -> what + ": fraction out of [0, 1]: " + seen);
                double before = last;
                assertTrue(f >= before, () -> what + ": progress went back: " + seen);
                last = f;
            }
            assertEquals(1, last, 0, () -> what + ": does not end at 1: " + seen);
            long between = seen.stream().filter(f -> f > 0 && f < 1).distinct().count();
            assertTrue(between >= partsAtLeast - 1, () -> what + ": expected " + (partsAtLeast - 1) + " values between 0 and 1: " + seen);
        }
    }

    private static Recorder read(Dataset d, String field) throws IOException {
        Recorder r = new Recorder();
        d.read(field, 0, r);
        return r;
    }

    @Test
    void aRawFieldReportsItsBytesAndEndsAtOne() throws IOException {
        Path f = TestData.dataset("fld/hydrogen.fld");
        Recorder r = new Recorder();
        VolumeIO.read(f, r);
        r.check("AVS", 1);
    }

    @Test
    void asciiVtiReportsAsItsTextIsRead() throws IOException {
        // the shared ascii file is several times the reader's 64 k character buffer
        Path f = TestData.dataset("vti/headsq-ascii.vti");
        assertTrue(Files.size(f) > 4 << 16, "a long text");
        Dataset d = VolumeIO.open(f);
        read(d, d.defaultField()).check("ascii VTI", 4);
    }

    @Test
    void aVectorsMagnitudeReportsItsChunks() throws IOException {
        // 3-component tuples for 48^3 voxels: the magnitude is read in chunks of 65536 tuples, two of them here
        int n = 48;
        double[] v = new double[3 * n * n * n];
        for (int i = 0; i < v.length; i++) {
            v[i] = i % 7;
        }
        VtiWriter w = new VtiWriter().dims(n, n, n).add("flow", DataType.FLOAT, 3, v);
        Dataset d = VolumeIO.open(w.write(tmp.resolve("flow.vti")));
        String magnitude = d.fields().stream().map(FieldInfo::name).filter(s -> s.endsWith("magnitude")).findFirst().orElseThrow();
        read(d, magnitude).check("VTI magnitude", 2);
    }

    @Test
    void niftiComponentsReportOneThirdEach() throws IOException {
        NiftiReaderTest.Nii h = new NiftiReaderTest.Nii();
        h.dims(2, 2, 1, 1, 3);
        double[] vals = {0, 1, 2, 3, 10, 11, 12, 13, 20, 21, 22, 23};
        Path f = tmp.resolve("vec.nii");
        Files.write(f, h.file(NiftiReaderTest.samples(16, ByteOrder.LITTLE_ENDIAN, vals)));
        Recorder r = read(NiftiReader.open(f), "NIFTI:magnitude");
        r.check("NIfTI magnitude", 3);
        assertTrue(r.seen.contains(1.0 / 3) && r.seen.contains(2.0 / 3), "a third for each component: " + r.seen);
    }

    @Test
    void oneNiftiComponentReportsItsOwnBytesUpToOne() throws IOException {
        NiftiReaderTest.Nii h = new NiftiReaderTest.Nii();
        h.dims(2, 2, 1, 1, 3);
        Path f = tmp.resolve("vec1.nii");
        Files.write(f, h.file(NiftiReaderTest.samples(16, ByteOrder.LITTLE_ENDIAN, new double[12])));
        // the last component alone is the whole of its read: from 0 to 1, not a third of it or past it
        read(NiftiReader.open(f), "NIFTI:2").check("NIfTI component 2", 1);
    }

    @Test
    void nrrdComponentsStoredAsVolumesReportOneThirdEach() throws IOException {
        // the vector axis last: each component is a whole volume, summed block by block
        int voxels = 8;
        ByteBuffer b = ByteBuffer.allocate(4 * 3 * voxels).order(ByteOrder.LITTLE_ENDIAN);
        for (int i = 0; i < 3 * voxels; i++) {
            b.putFloat(i);
        }
        String header = "NRRD0004\ndimension: 4\ntype: float\nsizes: 2 2 2 3\nencoding: raw\nendian: little\n"
                + "content: flow\nkinds: domain domain domain 3-vector\n\n";
        Path f = tmp.resolve("blocks.nrrd");
        Files.write(f, NiftiReaderTest.concat(header.getBytes(StandardCharsets.ISO_8859_1), b.array()));
        Recorder r = read(NrrdReader.open(f), "flow:magnitude");
        r.check("NRRD magnitude", 3);
        assertTrue(r.seen.contains(1.0 / 3) && r.seen.contains(2.0 / 3), "a third for each component: " + r.seen);
    }

    @Test
    void aFieldHeldInTheCacheIsDoneAtOnce() throws IOException {
        Dataset d = VolumeIO.open(TestData.dataset("fld/hydrogen.fld"));
        read(d, d.defaultField()).check("first read", 1);
        Recorder again = read(d, d.defaultField());
        again.check("cached read", 1);
        assertEquals(List.of(1.0), again.seen, "one step to the end");
    }
}
