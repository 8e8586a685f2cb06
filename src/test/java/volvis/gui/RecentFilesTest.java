package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.prefs.Preferences;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The recent files and the dialogs' folder, in a preferences node of the test's own (under target/, as the pom sets the root). */
class RecentFilesTest {
    @TempDir
    Path tmp;

    private Preferences node;

    @BeforeEach
    void node() {
        node = Preferences.userRoot().node("volvis-test-" + System.nanoTime());
    }

    @AfterEach
    void removeNode() throws Exception {
        node.removeNode();
    }

    @Test
    void theLastOpenedComesFirstOnceAndTheListKeepsTheNewestEight() throws Exception {
        RecentFiles r = new RecentFiles(node);
        List<Path> files = new ArrayList<>();
        for (int i = 0; i < RecentFiles.MAX + 2; i++) {
            files.add(Files.writeString(tmp.resolve("f" + i + ".fld"), ""));
            assertNull(r.add(files.get(i)));
        }
        // the newest first, the two oldest gone
        List<Path> want = new ArrayList<>();
        for (int i = RecentFiles.MAX + 1; i >= 2; i--) {
            want.add(files.get(i).toAbsolutePath().normalize());
        }
        assertEquals(want, r.list());
        // opened again: moved to the front, not listed twice
        assertNull(r.add(files.get(5)));
        assertEquals(files.get(5).toAbsolutePath().normalize(), r.list().get(0));
        assertEquals(RecentFiles.MAX, r.list().size());
        assertEquals(RecentFiles.MAX, r.list().stream().distinct().count());
        // a second reader of the same node sees the same list: it is stored, not held
        assertEquals(r.list(), new RecentFiles(node).list());
    }

    @Test
    void theDialogsStartInTheLastFileOrFoldersFolderAndInTheWorkingOneAtFirst() throws Exception {
        RecentFiles r = new RecentFiles(node);
        assertEquals(new java.io.File(System.getProperty("user.dir")), r.lastFolder());
        Path sub = Files.createDirectories(tmp.resolve("runs"));
        r.add(Files.writeString(sub.resolve("a.vti"), ""));
        assertEquals(sub.toAbsolutePath().normalize().toFile(), r.lastFolder(), "a file: its folder");
        Path series = Files.createDirectories(tmp.resolve("series"));
        r.add(series);
        assertEquals(tmp.toAbsolutePath().normalize().toFile(), r.lastFolder(), "a folder opened as a series: the folder holding it");
        // a folder that has gone since: the working one
        Path gone = Files.createDirectories(tmp.resolve("gone"));
        r.add(Files.writeString(gone.resolve("b.vti"), ""));
        Files.delete(gone.resolve("b.vti"));
        Files.delete(gone);
        assertEquals(new java.io.File(System.getProperty("user.dir")), r.lastFolder());
    }

    @Test
    void aFileRemovedFromTheListLeavesTheOthersInTheirOrder() throws Exception {
        RecentFiles r = new RecentFiles(node);
        Path a = Files.writeString(tmp.resolve("a.vti"), "");
        Path b = Files.writeString(tmp.resolve("b.vti"), "");
        Path c = Files.writeString(tmp.resolve("c.vti"), "");
        r.add(a);
        r.add(b);
        r.add(c);
        r.remove(b);
        assertEquals(java.util.List.of(c.toAbsolutePath().normalize(), a.toAbsolutePath().normalize()), r.list());
        // stored: a new reader of the node sees the same
        assertEquals(r.list(), new RecentFiles(node).list());
        r.remove(tmp.resolve("never.vti"));
        assertEquals(2, r.list().size());
    }
}
