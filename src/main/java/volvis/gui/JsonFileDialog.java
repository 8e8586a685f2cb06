package volvis.gui;

import java.awt.Component;
import java.nio.file.Path;
import java.util.Locale;
import javax.swing.JFileChooser;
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

    /** The file chosen to save, with ".json" added if the name lacks it, or null if the user cancelled. */
    static Path save(Component parent, String description) {
        JFileChooser fc = chooser(description);
        if (fc.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION) {
            return null;
        }
        Path f = fc.getSelectedFile().toPath();
        return f.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".json") ? f : f.resolveSibling(f.getFileName() + ".json");
    }

    private static JFileChooser chooser(String description) {
        JFileChooser fc = new JFileChooser(MainWindow.lastFolder());
        fc.setFileFilter(new FileNameExtensionFilter(description + " (*.json)", "json"));
        return fc;
    }
}
