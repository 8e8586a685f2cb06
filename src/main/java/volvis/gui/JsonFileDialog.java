package volvis.gui;

import java.awt.Component;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import javax.swing.JFileChooser;
import javax.swing.JOptionPane;
import javax.swing.filechooser.FileNameExtensionFilter;

/** Open and save dialogs for the transfer-function JSON files. */
final class JsonFileDialog {
    private JsonFileDialog() {
    }

    /** The file chosen to open, or null if the user cancelled; its folder is where the next dialog starts. */
    static Path open(Component parent, String description) {
        JFileChooser fc = chooser(description);
        if (fc.showOpenDialog(parent) != JFileChooser.APPROVE_OPTION) {
            return null;
        }
        Path f = fc.getSelectedFile().toPath();
        remember(f);
        return f;
    }

    /**
     * The file chosen to save, proposed as {@code proposed} (".json" added) in the last folder used, with ".json" added if
     * the name lacks it, or null if the user cancelled. A file that exists (under the name with ".json") is replaced only
     * if the user says so; otherwise the dialog comes back. Its folder is where the next dialog starts.
     */
    static Path save(Component parent, String description, String proposed) {
        JFileChooser fc = chooser(description);
        if (proposed != null && !proposed.isBlank()) {
            fc.setSelectedFile(withJson(fc.getCurrentDirectory().toPath().resolve(safeName(proposed))).toFile());
        }
        while (true) {
            if (fc.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION) {
                return null;
            }
            Path out = withJson(fc.getSelectedFile().toPath());
            if (!Files.exists(out) || JOptionPane.showConfirmDialog(parent, out.getFileName() + " exists. Replace it?", "Save",
                    JOptionPane.YES_NO_OPTION, JOptionPane.WARNING_MESSAGE) == JOptionPane.YES_OPTION) {
                remember(out);
                return out;
            }
        }
    }

    /** {@code name} as a file name: the characters a folder could not hold, or that would make it one, as "_". */
    static String safeName(String name) {
        return name.trim().replaceAll("[/\\\\:*?\"<>|\\p{Cntrl}]", "_");
    }

    private static void remember(Path f) {
        Path dir = f.toAbsolutePath().getParent();
        if (dir != null) {
            RecentFiles.forUser().setLastFolder(dir);
        }
    }

    /** {@code f}, with ".json" added if its name lacks it. */
    static Path withJson(Path f) {
        return f.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".json") ? f : f.resolveSibling(f.getFileName() + ".json");
    }

    private static JFileChooser chooser(String description) {
        JFileChooser fc = new JFileChooser(MainWindow.lastFolder());
        fc.setFileFilter(new FileNameExtensionFilter(description + " (*.json)", "json"));
        return fc;
    }
}
