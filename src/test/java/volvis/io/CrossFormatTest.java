package volvis.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.TestData;
import volvis.volume.Volume;

/** The same data written by different tools reads the same, whatever the format or the file's name. */
class CrossFormatTest {
    @TempDir
    Path tmp;

    @Test
    void headsqIsTheSameInNrrdDetachedNrrdGzipVtiAsciiAndAvs() throws IOException {
        float[] fld = VolumeIO.read(TestData.dataset("fld/headsq-ct.fld")).values();
        for (String f : new String[] {"nrrd/headsq.nhdr", "nrrd/headsq-gzip.nrrd", "vti/headsq-ascii.vti"}) {
            Volume v = VolumeIO.read(TestData.dataset(f));
            assertArrayEquals(fld, v.values(), f);
            assertArrayEquals(new double[] {3.2, 3.2, 1.5}, v.spacing(), 1e-9, f);
        }
    }

    @Test
    void theSameBrainInNiftiAndAvs() throws IOException {
        assertArrayEquals(VolumeIO.read(TestData.dataset("fld/mni-t1.fld")).values(),
                VolumeIO.read(TestData.dataset("nifti/mni-t1.nii.gz")).values());
        assertArrayEquals(VolumeIO.read(TestData.dataset("fld/mni-t1.fld")).values(),
                VolumeIO.open(TestData.dataset("vti/mni-tissues.vti")).read("t1", 0, LoadProgress.NONE).values());
    }

    @Test
    void aFileWithoutItsExtensionOpensByItsFirstBytes() throws IOException {
        Map<String, String> files = Map.of("fld/neghip.fld", "avs", "vti/vase.vti", "vti", "nrrd/headsq-gzip.nrrd", "nrrd",
                "nifti/avg152T1_RL.nii.gz", "nifti");
        for (Map.Entry<String, String> e : files.entrySet()) {
            Path copy = tmp.resolve("no-extension-" + e.getValue());
            Files.copy(TestData.dataset(e.getKey()), copy);
            Dataset d = VolumeIO.open(copy);
            assertEquals(e.getValue(), d.format(), e.getKey());
            Volume original = VolumeIO.read(TestData.dataset(e.getKey()));
            assertArrayEquals(original.values(), d.readDefault(LoadProgress.NONE).values(), e.getKey());
        }
        Path mha = tmp.resolve("mha-no-extension");
        Files.writeString(mha, "ObjectType = Image\nNDims = 3\nDimSize = 2 1 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n");
        Files.write(mha, new byte[] {7, 9}, java.nio.file.StandardOpenOption.APPEND);
        Dataset d = VolumeIO.open(mha);
        assertEquals("metaimage", d.format());
        assertArrayEquals(new float[] {7, 9}, d.readDefault(LoadProgress.NONE).values());
        Path txt = Files.writeString(tmp.resolve("notes"), "just some words");
        String m = org.junit.jupiter.api.Assertions.assertThrows(FileFormatException.class, () -> VolumeIO.open(txt)).getMessage();
        assertTrue(m.contains("unsupported file type"), m);
    }
}
