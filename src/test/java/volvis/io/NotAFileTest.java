package volvis.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Paths that are not regular files (a device, a pipe, a folder where a data file should be) and files the system will
 * not let us read: each is one line that names the file the user gave and says what it is, and none waits for ever.
 */
class NotAFileTest {
    @TempDir
    Path tmp;

    /** A link to /dev/zero under each reader's extension: without the check, the readers would read it for ever. */
    @Test
    void aDeviceIsRefusedAtOnce() throws IOException {
        Path zero = Path.of("/dev/zero");
        org.junit.jupiter.api.Assumptions.assumeTrue(Files.exists(zero), "no /dev/zero here");
        for (String ext : new String[] {"vti", "nii", "nrrd", "mha", "fld", "pvd"}) {
            Path link = Files.createSymbolicLink(tmp.resolve("zero." + ext), zero);
            IOException e = assertTimeoutPreemptively(Duration.ofSeconds(20), () -> assertThrows(IOException.class, () -> VolumeIO.open(link)));
            assertEquals(link + ": not a regular file (a device or a pipe)", e.getMessage(), ext);
        }
    }

    /** A named pipe nobody writes: opening it to read would block until someone did. */
    @Test
    void aPipeIsRefusedAtOnce() throws Exception {
        Path fifo = tmp.resolve("pipe.vti");
        Process p;
        try {
            p = new ProcessBuilder("mkfifo", fifo.toString()).start();
        } catch (IOException noMkfifo) {
            org.junit.jupiter.api.Assumptions.abort("no mkfifo here");
            return;
        }
        org.junit.jupiter.api.Assumptions.assumeTrue(p.waitFor() == 0 && Files.exists(fifo), "mkfifo failed");
        IOException e = assertTimeoutPreemptively(Duration.ofSeconds(20), () -> assertThrows(IOException.class, () -> VolumeIO.open(fifo)));
        assertEquals(fifo + ": not a regular file (a device or a pipe)", e.getMessage());
    }

    /** What each kind of path is called, and which paths opening would try (a glob of numbered files names no file). */
    @Test
    void eachKindOfPathIsNamed() throws IOException {
        Path file = Files.write(tmp.resolve("a.vti"), new byte[1]);
        Path folder = Files.createDirectory(tmp.resolve("d"));
        Path missing = tmp.resolve("missing.vti");
        assertEquals(null, VolumeIO.notAFile(file));
        assertEquals("is a folder, not a file", VolumeIO.notAFile(folder));
        assertEquals("no such file", VolumeIO.notAFile(missing));
        assertTrue(VolumeIO.mayOpen(file));
        assertTrue(VolumeIO.mayOpen(folder));
        assertTrue(VolumeIO.mayOpen(tmp.resolve("step_*.vti")), "a glob");
        org.junit.jupiter.api.Assertions.assertFalse(VolumeIO.mayOpen(missing));
        assertEquals("cannot be used (FileSystemException)", VolumeIO.reason(new java.nio.file.FileSystemException("x")));
    }

    /** A header whose separate data file is a folder: said to be a folder, under the header's name. */
    @Test
    void aFolderWhereTheDataFileShouldBeIsSaidToBeOne() throws IOException {
        Files.createDirectory(tmp.resolve("data"));
        Path nhdr = Files.writeString(tmp.resolve("a.nhdr"),
                "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nencoding: raw\nendian: little\ndata file: data\n", StandardCharsets.ISO_8859_1);
        IOException n = assertThrows(IOException.class, () -> VolumeIO.open(nhdr).readDefault(LoadProgress.NONE));
        assertEquals(nhdr + ": data file 'data' (" + tmp.resolve("data") + ") is a folder, not a file", n.getMessage());
        Path mhd = Files.writeString(tmp.resolve("a.mhd"),
                "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_SHORT\nElementDataFile = data\n", StandardCharsets.ISO_8859_1);
        IOException m = assertThrows(IOException.class, () -> VolumeIO.open(mhd).readDefault(LoadProgress.NONE));
        assertEquals(mhd + ": data file 'data' (ElementDataFile, " + tmp.resolve("data") + ") is a folder, not a file", m.getMessage());
    }

    /** A MetaImage header's fault in its separate .raw is said under the header's name, the file the user opened. */
    @Test
    void aMetaImageDataFileFaultNamesTheHeader() throws IOException {
        Files.write(tmp.resolve("short.raw"), new byte[10]);
        Path mhd = Files.writeString(tmp.resolve("b.mhd"),
                "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_SHORT\nElementDataFile = short.raw\n", StandardCharsets.ISO_8859_1);
        IOException e = assertThrows(IOException.class, () -> VolumeIO.open(mhd).readDefault(LoadProgress.NONE));
        assertTrue(e.getMessage().startsWith(mhd + ": data file " + tmp.resolve("short.raw") + ": truncated data"), e.getMessage());
    }

    /**
     * The file system's "permission denied" carries only the path; the readers' messages say the kind. (Made by hand:
     * the tests may run as a user whom no file mode stops.)
     */
    @Test
    void permissionDeniedIsSaidAsSuch() {
        Path raw = tmp.resolve("locked.raw");
        assertEquals(raw + ": cannot read: permission denied",
                DataStreams.fault(raw, null, new AccessDeniedException(raw.toString())).getMessage());
        assertEquals("other.raw: permission denied", VolumeIO.oneLine(new AccessDeniedException("other.raw")));
        assertEquals("permission denied", VolumeIO.reason(new AccessDeniedException("x")));
        assertEquals("no such file", VolumeIO.reason(new java.nio.file.NoSuchFileException("x")));
        assertEquals("Is a directory", VolumeIO.reason(new java.nio.file.FileSystemException("x", null, "Is a directory")));
    }
}
