package volvis.io;

import java.io.IOException;
import java.io.InputStream;
import java.io.InterruptedIOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Locale;
import volvis.volume.Volume;

/**
 * Opens volume files with the reader their extension, or failing that their first bytes, call for,
 * as {@link Dataset}s (headers read at once, values on demand, through a {@link CachedDataset}).
 */
public final class VolumeIO {
    @FunctionalInterface
    private interface Opener {
        Dataset open(Path file) throws IOException;
    }

    @FunctionalInterface
    private interface Magic {
        boolean matches(byte[] head);
    }

    private record Probe(Magic test, Opener opener) {
    }

    /** The reader each extension calls for, in the order file dialogs list them. */
    private static final Map<String, Opener> BY_EXTENSION = new LinkedHashMap<>();

    static {
        BY_EXTENSION.put("vti", VtiReader::open);
        BY_EXTENSION.put("pvd", SeriesReader::openPvd);
        BY_EXTENSION.put("nrrd", NrrdReader::open);
        BY_EXTENSION.put("nhdr", NrrdReader::open);
        BY_EXTENSION.put("nii", NiftiReader::open);
        BY_EXTENSION.put("nii.gz", NiftiReader::open);
        BY_EXTENSION.put("hdr", NiftiReader::open);
        BY_EXTENSION.put("hdr.gz", NiftiReader::open);
        BY_EXTENSION.put("img", NiftiReader::open);
        BY_EXTENSION.put("img.gz", NiftiReader::open);
        BY_EXTENSION.put("mha", MetaImageReader::open);
        BY_EXTENSION.put("mhd", MetaImageReader::open);
        BY_EXTENSION.put("fld", AvsReader::open);
    }

    /** Readers tried by their magic bytes when the extension is unknown; the most specific first. */
    private static final List<Probe> PROBES = List.of(
            new Probe(AvsReader::looksLikeAvs, AvsReader::open),
            new Probe(SeriesReader::looksLikePvd, SeriesReader::openPvd),
            new Probe(VtiReader::looksLikeVtkXml, VtiReader::open),
            new Probe(NrrdReader::looksLikeNrrd, NrrdReader::open),
            new Probe(NiftiReader::looksLikeNifti, NiftiReader::open),
            new Probe(MetaImageReader::looksLikeMetaImage, MetaImageReader::open));

    /** Extensions this build reads, for file dialogs ("nii.gz" as one). */
    public static final List<String> EXTENSIONS = List.copyOf(BY_EXTENSION.keySet());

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

    /** True if {@link #open} would try {@code file}: it exists, or its name is a glob of numbered files. */
    public static boolean mayOpen(Path file) {
        return Files.exists(file) || SeriesReader.isGlob(file);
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
        String notFile = notAFile(file);
        if (notFile != null) {
            // a pipe or a device: reading it could wait for ever or never end
            throw new FileFormatException(file, notFile);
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
            Opener byName = BY_EXTENSION.get(ext);
            if (byName != null) {
                return byName.open(file);
            }
            // a name that says nothing: the first bytes decide
            for (Probe p : PROBES) {
                if (p.test.matches(head)) {
                    return p.opener.open(file);
                }
            }
        } catch (FileFormatException | InterruptedIOException e) {
            throw e;
        } catch (IOException | RuntimeException e) {
            throw new FileFormatException(file, cannotRead(file, e), e);
        }
        if (head.length == 0) {
            throw new FileFormatException(file, "empty file");
        }
        throw new FileFormatException(file, "unsupported file type '" + (ext.isEmpty() ? "(none)" : "." + ext)
                + "' (VolVis reads: " + String.join(", ", EXTENSIONS.stream().map(x -> "." + x).toList()) + ")");
    }

    /**
     * Why {@code p} cannot be read as a file ("no such file", "is a folder", "not a regular file ..."), or null where it
     * is a regular file (links followed).
     */
    static String notAFile(Path p) {
        if (Files.isRegularFile(p)) {
            return null;
        }
        if (!Files.exists(p)) {
            return "no such file";
        }
        return Files.isDirectory(p) ? "is a folder, not a file" : "not a regular file (a device or a pipe)";
    }

    /**
     * An exception's message on one line, or its class name if it has none. A file system's exception without a reason
     * says its path and its kind ("permission denied"), not the path alone.
     */
    static String oneLine(Throwable e) {
        if (e instanceof java.nio.file.FileSystemException f && f.getReason() == null && f.getFile() != null) {
            return f.getFile() + ": " + reason(f);
        }
        String m = e.getMessage();
        if (m == null || m.isBlank()) {
            return e.getClass().getSimpleName();
        }
        return m.replaceAll("\\s*[\\r\\n]+\\s*", " ").trim();
    }

    /**
     * What went wrong with a file, without its path: the system's reason, or the kind of a file system's exception
     * that gave none ("permission denied"; the last three from making a folder), or the message. The command line's
     * errors say these kinds in the same words.
     */
    public static String reason(java.io.IOException e) {
        if (e instanceof java.nio.file.FileSystemException f) {
            if (f.getReason() != null) {
                return f.getReason();
            }
            return f instanceof AccessDeniedException ? "permission denied" : f instanceof NoSuchFileException ? "no such file"
                    : f instanceof java.nio.file.FileAlreadyExistsException ? "already exists, and is not a folder"
                    : f instanceof java.nio.file.NotDirectoryException ? "not a folder"
                    : f instanceof java.nio.file.DirectoryNotEmptyException ? "folder not empty"
                    : "cannot be used (" + f.getClass().getSimpleName() + ")";
        }
        return oneLine(e);
    }

    /**
     * "cannot read: " and what went wrong with {@code file}: where the fault is {@code file}'s own file system fault,
     * its kind alone (the message names the file already), else the fault's message, which names its own file.
     */
    static String cannotRead(Path file, Exception e) {
        if (e instanceof java.nio.file.FileSystemException fs && file.toString().equals(fs.getFile())) {
            return "cannot read: " + reason(fs);
        }
        return "cannot read: " + oneLine(e);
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
