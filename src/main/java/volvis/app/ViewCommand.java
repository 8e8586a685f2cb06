package volvis.app;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;
import volvis.gui.MainWindow;

@Command(name = "view", mixinStandardHelpOptions = true, version = "VolVis 0.1", description = "Open the window on FILE (or on the default dataset).")
final class ViewCommand implements Callable<Integer> {
    private static volatile boolean windowOpen;

    @Parameters(index = "0", paramLabel = "FILE", arity = "0..1")
    Path file;

    @Override
    public Integer call() {
        open(file);
        return 0;
    }

    static void open(Path file) {
        if (java.awt.GraphicsEnvironment.isHeadless()) {
            System.err.println("volvis: no display to open a window on (set DISPLAY, or use render, bench or info)");
            System.exit(1);
        }
        windowOpen = true;
        MainWindow.open(file);
    }

    /** True once a window was asked for: main must not exit then. */
    static boolean windowOpen() {
        return windowOpen;
    }
}
