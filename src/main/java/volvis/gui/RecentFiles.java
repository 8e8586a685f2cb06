package volvis.gui;

import java.io.File;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.prefs.BackingStoreException;
import java.util.prefs.Preferences;

/**
 * The recently opened files and the folder the file dialogs start in, kept in a preferences node
 * (the user's, or one a test gives). Each file is one key, so no list is ever too long for the store;
 * a store that refuses to write is reported to the caller, not swallowed.
 */
final class RecentFiles {
    static final int MAX = 8;
    private final Preferences node;

    RecentFiles(Preferences node) {
        this.node = node;
    }

    /** The user's preferences: the node "volvis" under the user root. */
    static RecentFiles forUser() {
        return new RecentFiles(Preferences.userRoot().node("volvis"));
    }

    List<Path> list() {
        List<Path> out = new ArrayList<>();
        for (int i = 0; i < MAX; i++) {
            String s = get("recent." + i);
            if (s != null && !s.isBlank()) {
                try {
                    out.add(Path.of(s));
                } catch (RuntimeException badPath) {
                    // an entry another system wrote: skip it
                }
            }
        }
        return out;
    }

    /**
     * Puts {@code file} first and remembers its folder for the dialogs. Returns null, or why the
     * list could not be stored (it still holds for this session).
     */
    String add(Path file) {
        Path abs = file.toAbsolutePath().normalize();
        List<Path> l = new ArrayList<>(list());
        l.remove(abs);
        l.add(0, abs);
        try {
            store(l);
            // the folder holding what was opened, a series folder's too: the dialogs then show it among its neighbours,
            // and an image saved next is not put inside the run
            setLastFolder(abs.getParent() != null ? abs.getParent() : abs);
            node.flush();
            return null;
        } catch (BackingStoreException | RuntimeException e) {
            return "the recent files could not be saved (" + (e.getMessage() != null ? e.getMessage() : e.toString()) + ")";
        }
    }

    /** Writes {@code l} as the list, its first {@link #MAX} entries (one too long for a preference is left out); not flushed. */
    private void store(List<Path> l) {
        for (int i = 0; i < MAX; i++) {
            String value = i < l.size() ? l.get(i).toString() : null;
            if (value == null || value.length() > Preferences.MAX_VALUE_LENGTH) {
                node.remove("recent." + i);
            } else {
                node.put("recent." + i, value);
            }
        }
    }

    /** Takes {@code file} off the list (it is not there any more); the rest keep their order. */
    void remove(Path file) {
        Path abs = file.toAbsolutePath().normalize();
        List<Path> l = new ArrayList<>(list());
        if (l.remove(abs)) {
            try {
                store(l);
                node.flush();
            } catch (BackingStoreException | RuntimeException e) {
                // the list stays as it was stored: the next open of the file says again that it is gone
            }
        }
    }

    /** The folder the file dialogs open in: the last used, else the working folder. */
    File lastFolder() {
        String s = get("lastFolder");
        if (s != null) {
            File f = new File(s);
            if (f.isDirectory()) {
                return f;
            }
        }
        return new File(System.getProperty("user.dir"));
    }

    void setLastFolder(Path dir) {
        if (dir != null) {
            try {
                node.put("lastFolder", dir.toString());
            } catch (RuntimeException tooLong) {
                // a folder path longer than the store takes: the dialogs start elsewhere next time
            }
        }
    }

    private String get(String key) {
        try {
            return node.get(key, null);
        } catch (RuntimeException unreadable) {
            return null;
        }
    }
}
