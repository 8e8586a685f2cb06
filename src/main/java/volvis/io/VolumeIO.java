package volvis.io;

import java.io.IOException;
import java.io.InputStream;
import java.io.InterruptedIOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import volvis.volume.Volume;

/**
 * Opens volume files with the reader their extension, or failing that their first bytes, call for,
 * as {@link Dataset}s (headers read at once, values on demand, through a {@link CachedDataset}).
 */
public final class VolumeIO {
    /** Extensions this build reads, for file dialogs ("nii.gz" as one). */
    public static final List<String> EXTENSIONS = List.of("fld", "vti", "pvd");

    private VolumeIO() {
    }

    /** The default field of the first step of {@code file}. */
    public static Volume read(Path file) throws IOException {
        return read(file, LoadProgress.NONE);
    }

    public static Volume read(Path file, LoadProgress progress) throws IOException {
        return open(file).readDefault(progress);
    }

    /**
     * Opens {@code file}. Every problem is a {@link FileFormatException} whose message is one line
     * naming the file; a cancelled load (interrupted thread) is an {@link InterruptedIOException}.
     */
    public static Dataset open(Path file) throws IOException {
        return new CachedDataset(openUncached(file));
    }

    static Dataset openUncached(Path file) throws IOException {
        if (!Files.exists(file)) {
            if (SeriesReader.isGlob(file)) {
                return SeriesReader.openNumbered(file);
            }
            throw new FileFormatException(file, "no such file");
        }
        if (Files.isDirectory(file)) {
            return SeriesReader.openNumbered(file);
        }
        String ext = extension(file);
        byte[] head;
        try (InputStream in = Files.newInputStream(file)) {
            head = in.readNBytes(512);
        } catch (NoSuchFileException e) {
            throw new FileFormatException(file, "no such file", e);
        } catch (AccessDeniedException e) {
            throw new FileFormatException(file, "permission denied", e);
        }
        try {
            if (ext.equals("fld")) {
                return AvsReader.open(file);
            }
            if (ext.equals("vti")) {
                return VtiReader.open(file);
            }
            if (ext.equals("pvd")) {
                return SeriesReader.openPvd(file);
            }
            // a name that says nothing: the first bytes decide
            if (AvsReader.looksLikeAvs(head)) {
                return AvsReader.open(file);
            }
            if (SeriesReader.looksLikePvd(head)) {
                return SeriesReader.openPvd(file);
            }
            if (VtiReader.looksLikeVtkXml(head)) {
                return VtiReader.open(file);
            }
        } catch (FileFormatException | InterruptedIOException e) {
            throw e;
        } catch (IOException | RuntimeException e) {
            throw new FileFormatException(file, "cannot read: " + oneLine(e), e);
        }
        throw new FileFormatException(file, "unsupported file type '" + (ext.isEmpty() ? "(none)" : "." + ext)
                + "' (VolVis reads: " + String.join(", ", EXTENSIONS.stream().map(x -> "." + x).toList()) + ")");
    }

    /** An exception's message on one line, or its class name if it has none. */
    static String oneLine(Throwable e) {
        String m = e.getMessage();
        if (m == null || m.isBlank()) {
            return e.getClass().getSimpleName();
        }
        return m.replaceAll("\\s*[\\r\\n]+\\s*", " ").trim();
    }

    /** The extension, lower case, with ".gz" kept with the one before it ("nii.gz"). */
    public static String extension(Path file) {
        String s = file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (s.endsWith(".gz")) {
            String inner = s.substring(0, s.length() - 3);
            int dot = inner.lastIndexOf('.');
            return dot > 0 ? inner.substring(dot + 1) + ".gz" : "gz";
        }
        int dot = s.lastIndexOf('.');
        return dot > 0 ? s.substring(dot + 1) : "";
    }
}
