package volvis.app;

import java.nio.file.NoSuchFileException;

/** Turns an exception into the one line a user reads. */
final class Errors {
    private Errors() {
    }

    static String oneLine(Throwable t) {
        if (t instanceof NoSuchFileException e) {
            return e.getFile() + ": no such file";
        }
        if (t instanceof java.nio.file.FileSystemException e && e.getReason() == null && e.getFile() != null) {
            // the file system's exceptions say only the path unless the system gave a reason: their kind is the problem
            return e.getFile() + ": " + volvis.io.VolumeIO.reason(e);
        }
        if (t instanceof OutOfMemoryError) {
            return "out of memory: " + t.getMessage() + " (raise -Xmx)";
        }
        String m = t.getMessage();
        if (m == null || m.isBlank()) {
            m = t.getClass().getSimpleName();
        }
        return m.replace('\n', ' ');
    }
}
