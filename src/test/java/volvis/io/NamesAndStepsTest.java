package volvis.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.volume.DataType;
import volvis.volume.Volume;

/** What readers call things (extensions, field names from labels or file names) and how they refuse a step that is not there. */
class NamesAndStepsTest {
    @TempDir
    Path tmp;

    @Test
    void extensionsKeepGzipWithTheOneBefore() {
        assertEquals("nii.gz", VolumeIO.extension(Path.of("dir.v2/Brain.NII.GZ")));
        assertEquals("gz", VolumeIO.extension(Path.of("data.gz")));
        assertEquals("gz", VolumeIO.extension(Path.of(".x.gz")), "a name that is only a hidden file's dot before .gz");
        assertEquals("fld", VolumeIO.extension(Path.of("a.b.fld")));
        assertEquals("", VolumeIO.extension(Path.of("dir.d/README")));
        assertEquals("", VolumeIO.extension(Path.of(".hidden")), "a leading dot is no extension");
        assertEquals("vti", VolumeIO.extension(Path.of("x.vti")));
    }

    @Test
    void aFaultWithoutAMessageIsNamedByItsClassAndAMessageIsPutOnOneLine() {
        assertEquals("EOFException", VolumeIO.oneLine(new java.io.EOFException()));
        assertEquals("IllegalStateException", VolumeIO.oneLine(new IllegalStateException(" \n ")), "a blank message");
        assertEquals("bad header at line 2", VolumeIO.oneLine(new IOException("bad header\r\n   at line 2 \n")));
    }

    private Path fld(String name, String label) throws IOException {
        String h = "# AVS field file\nndim=3\ndim1=2\ndim2=2\ndim3=1\nnspace=3\nveclen=1\ndata=byte\nfield=uniform\n"
                + (label == null ? "" : "label=" + label + "\n");
        byte[] head = h.getBytes(StandardCharsets.US_ASCII);
        byte[] f = new byte[head.length + 2 + 4];
        System.arraycopy(head, 0, f, 0, head.length);
        f[head.length] = 12;
        f[head.length + 1] = 12;
        return Files.write(tmp.resolve(name), f);
    }

    @Test
    void anAvsFieldIsNamedByItsLabelOrElseByItsFile() throws IOException {
        assertEquals("density", VolumeIO.read(fld("a.b.fld", "density")).name());
        assertEquals("a.b", VolumeIO.read(fld("a.b.fld", null)).name(), "the name without its last extension");
        assertEquals("blank", VolumeIO.read(fld("blank.fld", "  ")).name(), "a blank label names nothing");
        assertEquals(".fld", AvsReader.read(fld(".fld", null), LoadProgress.NONE).name(), "a hidden file's leading dot is no extension");
        // the writer's label reads back as the name
        Volume v = new Volume("tissue", DataType.BYTE, new int[] {2, 2, 1}, new double[] {1, 1, 1}, new double[] {0, 0, 0}, new float[4]);
        Path w = tmp.resolve("w.fld");
        AvsWriter.write(v, w, null);
        assertEquals("tissue", VolumeIO.read(w).name());
        assertTrue(Files.readString(w, StandardCharsets.ISO_8859_1).startsWith("# AVS"), "no comment line when none is given");
    }

    @Test
    void aStepPastTheLastNamesTheStepsThereAre() throws IOException {
        Path dir = Files.createDirectories(tmp.resolve("run"));
        for (int i = 1; i <= 3; i++) {
            new VtiWriter().dims(2, 2, 2).add("rho", DataType.FLOAT, 1, new double[8]).write(dir.resolve("s" + i + ".vti"));
        }
        Dataset d = VolumeIO.open(dir);
        assertEquals(dir, d.file());
        FileFormatException e = assertThrows(FileFormatException.class, () -> d.read("rho", 3, LoadProgress.NONE));
        assertTrue(e.getMessage().contains("no time step 3 (steps 0 to 2)"), e.getMessage());
        assertThrows(FileFormatException.class, () -> d.read("rho", -1, LoadProgress.NONE));
        assertEquals(0, d.read("rho", 2, LoadProgress.NONE).values()[0], 0);
        // a single file has one step
        Dataset one = VolumeIO.open(dir.resolve("s1.vti"));
        assertEquals(dir.resolve("s1.vti"), one.file());
        FileFormatException e1 = assertThrows(FileFormatException.class, () -> one.read("rho", 1, LoadProgress.NONE));
        assertTrue(e1.getMessage().contains("step 1"), e1.getMessage());
    }

    @Test
    void twoFilesOfOneStepNumberAreNamed() throws IOException {
        Path dir = Files.createDirectories(tmp.resolve("dup"));
        for (String n : new String[] {"a1.vti", "a01.vti", "a2.vti"}) {
            new VtiWriter().dims(2, 2, 2).add("rho", DataType.FLOAT, 1, new double[8]).write(dir.resolve(n));
        }
        FileFormatException e = assertThrows(FileFormatException.class, () -> VolumeIO.open(dir));
        assertTrue(e.getMessage().contains("two files have step number 1 (a"), e.getMessage());
        assertTrue(e.getMessage().contains("a1.vti") && e.getMessage().contains("a01.vti") && !e.getMessage().contains("a2.vti"),
                "the two files of that number, not the next: " + e.getMessage());
    }
}
