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
     * a write that fails part way (a full disk) leaves no broken image and an older image of that name as it was. The
     * stream is ours, on that file: ImageIO's own stream over an output stream caches in a temporary file of its own,
     * whose failure on a full disk it reports as a stack trace from a thread of its own. A device or a pipe is written
     * as it is.
     */
    static void write(BufferedImage img, Path file, Encoder encoder) throws IOException {
        Path parent = file.toAbsolutePath().getParent();
        if (parent != null && !java.nio.file.Files.isDirectory(parent)) {
            throw new IOException(file + ": folder " + parent + " does not exist");
        }
        if (java.nio.file.Files.isDirectory(file)) {
            throw new IOException(file + ": is a folder; give a file name for the image");
        }
        if (java.nio.file.Files.exists(file) && !java.nio.file.Files.isRegularFile(file)) {
            // a device or a pipe (/dev/stdout for a script's pipe): written as it is, never replaced by a file
            // the image stream leaves its destination open when it closes: the device's stream is closed here
            try (java.io.OutputStream device = new java.io.BufferedOutputStream(java.nio.file.Files.newOutputStream(file));
                 javax.imageio.stream.ImageOutputStream out = new javax.imageio.stream.MemoryCacheImageOutputStream(device)) {
                encoder.encode(img, out);
            } catch (IOException e) {
                throw new IOException(file + ": cannot write: " + (e.getMessage() != null ? e.getMessage() : e.toString()), e);
            }
            return;
        }
        Path part = null;
        try {
            part = java.nio.file.Files.createTempFile(parent, "." + file.getFileName(), ".part");
            try (javax.imageio.stream.FileImageOutputStream out = new javax.imageio.stream.FileImageOutputStream(part.toFile())) {
                encoder.encode(img, out);
            }
            try {
                java.nio.file.Files.move(part, file, java.nio.file.StandardCopyOption.REPLACE_EXISTING,
                        java.nio.file.StandardCopyOption.ATOMIC_MOVE);
            } catch (java.nio.file.AtomicMoveNotSupportedException e) {
                java.nio.file.Files.move(part, file, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
            }
            part = null;
        } catch (java.nio.file.AccessDeniedException e) {
            throw new IOException(file + ": cannot write: permission denied", e);
        } catch (IOException e) {
            throw new IOException(file + ": cannot write: " + (e.getMessage() != null ? e.getMessage() : e.toString()), e);
        } finally {
            if (part != null) {
                java.nio.file.Files.deleteIfExists(part);
            }
        }
    }
}
