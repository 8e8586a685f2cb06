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

    public static BufferedImage image(RenderResult r) {
        BufferedImage img = new BufferedImage(r.width(), r.height(), BufferedImage.TYPE_INT_RGB);
        img.setRGB(0, 0, r.width(), r.height(), r.argb(), 0, r.width());
        return img;
    }

    public static void write(RenderResult r, Path file) throws IOException {
        write(image(r), file);
    }

    public static void write(BufferedImage img, Path file) throws IOException {
        Path parent = file.toAbsolutePath().getParent();
        if (parent != null && !java.nio.file.Files.isDirectory(parent)) {
            throw new IOException(file + ": folder " + parent + " does not exist");
        }
        if (java.nio.file.Files.isDirectory(file)) {
            throw new IOException(file + ": is a folder; give a file name for the image");
        }
        // the stream is opened here, not by ImageIO, which prints a stack trace of its own when it cannot open a file
        try (java.io.OutputStream out = new java.io.BufferedOutputStream(java.nio.file.Files.newOutputStream(file))) {
            if (!ImageIO.write(img, "png", out)) {
                throw new IOException(file + ": no PNG writer available");
            }
        } catch (java.nio.file.AccessDeniedException e) {
            throw new IOException(file + ": cannot write: permission denied", e);
        } catch (IOException e) {
            throw new IOException(file + ": cannot write: " + e.getMessage(), e);
        }
    }
}
