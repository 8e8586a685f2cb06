package volvis.io;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import volvis.render.RenderResult;

/** Writes rendered frames as PNG files. */
public final class Png {
    private Png() {
    }

    /** Bytes a pixel of an image holds while it is rendered and written: the frame, its first and last hit, the image written. */
    public static final int BYTES_PER_PIXEL = 16;

    /**
     * Null if a {@code w} x {@code h} image can be rendered and written in the heap as it is, otherwise why not: "a 16384 x
     * 16384 image needs 4.0 GB but the heap has 0.4 GB free (raise -Xmx or make it smaller)". Asked before rendering, so
     * that a size too large for the heap is said as such, not as a fault of the data.
     */
    public static String refusal(long w, long h) {
        String why = volvis.volume.MemoryBudget.refusal(BYTES_PER_PIXEL * w * h);
        return why == null ? null : "a " + w + " x " + h + " image " + why.replace("(raise -Xmx)", "(raise -Xmx or make it smaller)");
    }

    /**
     * As {@link #refusal}, judged against the heap's largest size without a collection (so that the event thread may ask):
     * null unless a {@code w} x {@code h} image can never fit, however much is freed.
     */
    public static String neverFits(long w, long h) {
        long bytes = BYTES_PER_PIXEL * w * h;
        long max = Runtime.getRuntime().maxMemory();
        return bytes <= max ? null : "a " + w + " x " + h + " image needs " + volvis.volume.MemoryBudget.formatBytes(bytes)
                + " but the heap holds at most " + volvis.volume.MemoryBudget.formatBytes(max) + " (raise -Xmx or make it smaller)";
    }

    public static BufferedImage image(RenderResult r) {
        BufferedImage img = new BufferedImage(r.width(), r.height(), BufferedImage.TYPE_INT_RGB);
        img.setRGB(0, 0, r.width(), r.height(), r.argb(), 0, r.width());
        return img;
    }

    public static void write(RenderResult r, Path file) throws IOException {
        write(image(r), file);
    }

    public static void write(BufferedImage img, Path file) throws IOException {
        write(img, file, (image, out) -> {
            if (!ImageIO.write(image, "png", out)) {
                throw new IOException("no PNG writer available");
            }
        });
    }

    /** Writes an image to an open stream (ImageIO's PNG writer; tests give one that fails part way, as a full disk does). */
    interface Encoder {
        void encode(BufferedImage img, javax.imageio.stream.ImageOutputStream out) throws IOException;
    }

    /**
     * {@code img} as {@code file}, whole or not at all: encoded into a new file beside it, which then takes its name, so that
     * a write that fails part way (a full disk) leaves no broken image and an older image of that name as it was. The new
     * file is made with the user's default permissions, and an older image's are kept. A link is followed: its target is
     * replaced so, and the link stays. Written as it is, through its name, is anything else: a device or a pipe
     * (/dev/stdout, a link to one), and a file in a folder where no new file may be made. The stream is ours, on that
     * file: ImageIO's own stream over an output stream caches in a temporary file of its own, whose failure on a full disk
     * it reports as a stack trace from a thread of its own.
     */
    static void write(BufferedImage img, Path file, Encoder encoder) throws IOException {
        Path parent = file.toAbsolutePath().getParent();
        if (parent != null && !java.nio.file.Files.isDirectory(parent)) {
            throw new IOException(file + ": folder " + parent + " does not exist");
        }
        if (java.nio.file.Files.isDirectory(file)) {
            throw new IOException(file + ": is a folder; give a file name for the image");
        }
        // the file the name stands for: a link's target, or none where the link leads to no file (/proc/self/fd/1 of a pipe)
        Path target = file;
        if (java.nio.file.Files.isSymbolicLink(file)) {
            try {
                target = file.toRealPath();
            } catch (IOException e) {
                target = null;
            }
        }
        if (target == null || (java.nio.file.Files.exists(target) && !java.nio.file.Files.isRegularFile(target))) {
            writeThrough(img, file, encoder);
            return;
        }
        Path part;
        try {
            part = newPart(target);
        } catch (java.nio.file.AccessDeniedException e) {
            // a folder that takes no new file (the image itself may still be writable): written in place
            writeThrough(img, file, encoder);
            return;
        } catch (IOException e) {
            throw cannotWrite(file, e);
        }
        try {
            try (javax.imageio.stream.FileImageOutputStream out = new javax.imageio.stream.FileImageOutputStream(part.toFile())) {
                encoder.encode(img, out);
            }
            if (java.nio.file.Files.exists(target)) {
                try {
                    java.nio.file.Files.setPosixFilePermissions(part, java.nio.file.Files.getPosixFilePermissions(target));
                } catch (UnsupportedOperationException e) {
                    // no POSIX permissions here: the new file's stand
                }
            }
            try {
                java.nio.file.Files.move(part, target, java.nio.file.StandardCopyOption.REPLACE_EXISTING,
                        java.nio.file.StandardCopyOption.ATOMIC_MOVE);
            } catch (java.nio.file.AtomicMoveNotSupportedException e) {
                java.nio.file.Files.move(part, target, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
            }
            part = null;
        } catch (IOException e) {
            throw cannotWrite(file, e);
        } finally {
            if (part != null) {
                java.nio.file.Files.deleteIfExists(part);
            }
        }
    }

    /**
     * A new empty file beside {@code target}, hidden and named after it (its first 32 characters, so that a long name
     * still leaves room), with the permissions a new file of the user's gets.
     */
    private static Path newPart(Path target) throws IOException {
        String name = target.getFileName().toString();
        String stem = "." + (name.length() > 32 ? name.substring(0, 32) : name) + ".";
        Path dir = target.toAbsolutePath().getParent();
        for (int attempt = 0; ; attempt++) {
            Path part = dir.resolve(stem + Long.toHexString(java.util.concurrent.ThreadLocalRandom.current().nextLong()) + ".part");
            try {
                return java.nio.file.Files.createFile(part);
            } catch (java.nio.file.FileAlreadyExistsException e) {
                if (attempt > 8) {
                    throw e;
                }
            }
        }
    }

    /** "FILE: cannot write: " and why: "permission denied" where the system refused, else the fault's own words. */
    private static IOException cannotWrite(Path file, IOException e) {
        return new IOException(file + ": cannot write: " + (e instanceof java.nio.file.AccessDeniedException ? "permission denied"
                : e.getMessage() != null ? e.getMessage() : e.toString()), e);
    }

    /** {@code img} written through {@code file}'s name as it is (a device, a pipe, a file in a folder that takes no new one). */
    private static void writeThrough(BufferedImage img, Path file, Encoder encoder) throws IOException {
        // the image stream leaves its destination open when it closes: the destination's stream is closed here
        try (java.io.OutputStream device = new java.io.BufferedOutputStream(java.nio.file.Files.newOutputStream(file));
             javax.imageio.stream.ImageOutputStream out = new javax.imageio.stream.MemoryCacheImageOutputStream(device)) {
            encoder.encode(img, out);
        } catch (IOException e) {
            throw cannotWrite(file, e);
        }
    }
}
