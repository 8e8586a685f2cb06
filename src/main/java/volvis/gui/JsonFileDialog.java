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

    /** The file chosen to open, or null if the user cancelled. */
    static Path open(Component parent, String description) {
        JFileChooser fc = chooser(description);
        return fc.showOpenDialog(parent) == JFileChooser.APPROVE_OPTION ? fc.getSelectedFile().toPath() : null;
    }

    /**
     * The file chosen to save, with ".json" added if the name lacks it, or null if the user cancelled. A file that
     * exists (under the name with ".json") is replaced only if the user says so; otherwise the dialog comes back.
     */
    static Path save(Component parent, String description) {
        JFileChooser fc = chooser(description);
        while (true) {
            if (fc.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION) {
                return null;
            }
            Path out = withJson(fc.getSelectedFile().toPath());
            if (!Files.exists(out) || JOptionPane.showConfirmDialog(parent, out.getFileName() + " exists. Replace it?", "Save",
                    JOptionPane.YES_NO_OPTION, JOptionPane.WARNING_MESSAGE) == JOptionPane.YES_OPTION) {
                return out;
            }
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
