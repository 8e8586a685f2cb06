package volvis.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import volvis.volume.Volume;

/** Opens a volume file with the reader its extension, or failing that its first bytes, call for. */
public final class VolumeIO {
    /** Extensions this build reads, for file dialogs. */
    public static final List<String> EXTENSIONS = List.of("fld");

    private VolumeIO() {
    }

    public static Volume read(Path file) throws IOException {
        return read(file, LoadProgress.NONE);
    }

    /**
     * Reads {@code file}. Every problem is a {@link FileFormatException} whose message is one line
     * naming the file; a cancelled load (interrupted thread) is an {@link java.io.InterruptedIOException}.
     */
    public static Volume read(Path file, LoadProgress progress) throws IOException {
        if (Files.isDirectory(file)) {
            throw new FileFormatException(file, "is a folder, not a volume file");
        }
        if (!Files.exists(file)) {
            throw new FileFormatException(file, "no such file");
        }
        String ext = extension(file);
        byte[] head;
        try (InputStream in = Files.newInputStream(file)) {
            head = in.readNBytes(16);
        } catch (NoSuchFileException e) {
            throw new FileFormatException(file, "no such file", e);
        } catch (AccessDeniedException e) {
            throw new FileFormatException(file, "permission denied", e);
        }
        try {
            if (ext.equals("fld") || AvsReader.looksLikeAvs(head)) {
                return AvsReader.read(file, progress);
            }
        } catch (FileFormatException | java.io.InterruptedIOException e) {
            throw e;
        } catch (IOException e) {
            throw new FileFormatException(file, "cannot read: " + e.getMessage(), e);
        }
        throw new FileFormatException(file, "unsupported file type '" + (ext.isEmpty() ? "(none)" : "." + ext)
                + "' (VolVis reads: " + String.join(", ", EXTENSIONS.stream().map(x -> "." + x).toList()) + ")");
    }

    static String extension(Path file) {
        String s = file.getFileName().toString();
        int dot = s.lastIndexOf('.');
        return dot > 0 ? s.substring(dot + 1).toLowerCase(Locale.ROOT) : "";
    }
}
