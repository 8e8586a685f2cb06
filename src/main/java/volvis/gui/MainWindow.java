package volvis.gui;

import java.nio.file.Path;

public final class MainWindow {
    public static void open(Path file) {
    }
}
