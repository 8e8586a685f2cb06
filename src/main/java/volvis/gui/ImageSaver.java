package volvis.gui;

import java.awt.Component;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ExecutionException;
import java.util.function.Consumer;
import java.util.function.Supplier;
import javax.swing.JFileChooser;
import javax.swing.JOptionPane;
import javax.swing.SwingWorker;
import javax.swing.filechooser.FileNameExtensionFilter;
import volvis.io.Png;
import volvis.render.RenderResult;

/**
 * File > Save image: the selected pane's view at its size or another, or every pane as one
 * comparison with the labels. Proposes {@code <dataset>-<mode>.png} in the last folder and asks
 * before overwriting. Frames at another size are rendered in the background.
 */
final class ImageSaver {
    private final Component parent;
    private final Supplier<Pane> selected;
    private final Supplier<List<Pane>> panes;
    private final RecentFiles recent;
    private final Consumer<String> status;

    ImageSaver(Component parent, Supplier<Pane> selected, Supplier<List<Pane>> panes, RecentFiles recent, Consumer<String> status) {
        this.parent = parent;
        this.selected = selected;
        this.panes = panes;
        this.recent = recent;
        this.status = status;
    }

    /** The dialogs: size (one pane), then the file. */
    // the workers save() and saveComparison() return report their own failures in done(); the dialog
    // has no use for them
    @SuppressWarnings("FutureReturnValueIgnored")
    void ask() {
        Pane p = selected.get();
        VolumeView.ShownFrame shown = p.view.currentFrame();
        Dataset d = p.state.dataset();
        if (shown == null || d == null) {
            return;
        }
        if (panes.get().size() > 1) {
            Path out = chooseFile(baseName(d) + "-comparison.png");
            if (out != null) {
                saveComparison(out);
            }
            return;
        }
        RenderResult r = shown.result();
        String answer = r.width() + " x " + r.height();
        int w;
        int h;
        // a size refused is said, and the question comes back with what was typed, to be mended or cancelled
        while (true) {
            answer = (String) JOptionPane.showInputDialog(parent, "Image size in pixels (width x height):", "Save image",
                    JOptionPane.QUESTION_MESSAGE, null, null, answer);
            if (answer == null) {
                return;
            }
            int[] size = parseSize(answer);
            String why;
            if (size == null) {
                why = "'" + answer + "' is not a size such as 1024 x 768";
            } else if (size[0] < 1 || size[1] < 1 || size[0] > 16384 || size[1] > 16384) {
                why = "the size must lie between 1 and 16384 pixels a side";
            } else {
                // before the file is asked for: a size the heap can never hold is said as such (no collection here, on the
                // event thread; the worker checks the room there is before it renders)
                why = Png.neverFits(size[0], size[1]);
            }
            if (why == null) {
                w = size[0];
                h = size[1];
                break;
            }
            MainWindow.reportError(parent, "Save image", why);
        }
        Path out = chooseFile(baseName(d) + "-" + p.state.settings().mode().label() + ".png");
        if (out != null) {
            save(out, w, h);
        }
    }

    /** "mni-t1" for mni-t1.fld, "head.nii" for head.nii.gz: the start of a proposed file name. */
    static String baseName(Dataset d) {
        String t = d.file() != null ? d.file().getFileName().toString() : "phantom";
        if (t.toLowerCase(Locale.ROOT).endsWith(".gz")) {
            t = t.substring(0, t.length() - 3);
        }
        int dot = t.lastIndexOf('.');
        return dot > 0 ? t.substring(0, dot) : t;
    }

    private Path chooseFile(String proposed) {
        JFileChooser fc = new JFileChooser(recent.lastFolder());
        fc.setFileFilter(new FileNameExtensionFilter("PNG images", "png"));
        fc.setSelectedFile(new File(recent.lastFolder(), proposed));
        while (true) {
            if (fc.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION) {
                return null;
            }
            Path out0 = fc.getSelectedFile().toPath();
            Path out = out0.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".png") ? out0
                    : out0.resolveSibling(out0.getFileName() + ".png");
            if (Files.exists(out) && JOptionPane.showConfirmDialog(parent, out.getFileName() + " exists. Replace it?", "Save image",
                    JOptionPane.YES_NO_OPTION, JOptionPane.WARNING_MESSAGE) != JOptionPane.YES_OPTION) {
                continue;
            }
            recent.setLastFolder(out.toAbsolutePath().getParent());
            return out;
        }
    }

    /** Writes the selected pane's view as a {@code w} x {@code h} PNG in the background; returns the worker. */
    SwingWorker<Void, Void> save(Path out, int w, int h) {
        Pane p = selected.get();
        VolumeView.ShownFrame shown = p.view.currentFrame();
        // the transfer functions are copied here, on the event thread, not read by the worker
        var scene = RenderController.snapshot(p.state.dataset());
        RenderResult r = shown.result();
        VolumeView.ShownFrame cam = new VolumeView.ShownFrame(null, shown.modelview(),
                rescaleProjection(shown.projection(), r.width() / (double) r.height(), w / (double) h));
        var settings = p.state.settings();
        var legend = p.view.legend();
        // the frame on screen is the image only if it is current (showsCurrent); else the still is rendered
        boolean current = showsCurrent(p, shown);
        status.accept("Saving " + out.getFileName() + "...");
        SwingWorker<Void, Void> worker = new SwingWorker<>() {
            @Override
            protected Void doInBackground() throws Exception {
                String room = Png.refusal(w, h);
                if (room != null) {
                    throw new java.io.IOException(room);
                }
                RenderResult still = (current && w == r.width() && h == r.height()) ? r
                        : p.controller.renderStill(scene, settings, cam, w, h);
                Png.write(volvis.io.ColourLegend.image(still, legend), out);
                return null;
            }

            @Override
            protected void done() {
                finish(this, out);
            }
        };
        worker.execute();
        return worker;
    }

    /**
     * True if {@code f}, the frame pane {@code p} shows, is its picture as the settings say: a full-quality frame with
     * nothing newer on its way (not just after an edit, whose frame is queued; not while the gradient is computed, when
     * the frame is unshaded or the 2D mode's empty view). Event thread.
     */
    private static boolean showsCurrent(Pane p, VolumeView.ShownFrame f) {
        return f != null && !f.result().interactive() && p.controller.isIdle() && !p.state.isAdjusting();
    }

    /** Pixels between the panes of a saved comparison, and their colour. */
    static final int PANE_GAP = 4;
    static final int PANE_GAP_RGB = 0x505050;

    /** What one pane of a comparison holds when it is saved: its frame, and what renders it again if that is not current. */
    private record PaneShot(VolumeView.ShownFrame frame, boolean current, Pane pane, volvis.render.Scene scene,
                            volvis.render.RenderSettings settings, volvis.io.ColourLegend legend, String label) {
    }

    /**
     * Writes every pane's image into one PNG, laid out as on screen with {@link #PANE_GAP} pixels between them, each with
     * its label in its corner; returns the
     * worker. A pane whose frame on screen is not its current picture (an edit's frame still on its way, the unshaded
     * frame before the gradient, the 2D mode's empty view) is rendered again from its settings, as Save image does.
     */
    SwingWorker<Void, Void> saveComparison(Path out) {
        List<Pane> all = panes.get();
        int cols = all.size() == 1 ? 1 : 2;
        int rows = (all.size() + cols - 1) / cols;
        int cw = 0;
        int ch = 0;
        List<PaneShot> shots = new ArrayList<>();
        for (Pane p : all) {
            VolumeView.ShownFrame f = p.view.currentFrame();
            boolean current = showsCurrent(p, f);
            // the transfer functions are copied here, on the event thread, not read by the worker
            var scene = p.state.dataset() != null ? RenderController.snapshot(p.state.dataset()) : null;
            shots.add(new PaneShot(f, current, p, scene, p.state.settings(), p.view.legend(), p.view.label()));
            if (f != null) {
                cw = Math.max(cw, f.result().width());
                ch = Math.max(ch, f.result().height());
            }
        }
        if (cw == 0) {
            return null;
        }
        int width = cw;
        int height = ch;
        status.accept("Saving " + out.getFileName() + "...");
        SwingWorker<Void, Void> worker = new SwingWorker<>() {
            @Override
            protected Void doInBackground() throws Exception {
                BufferedImage img = new BufferedImage(cols * width + (cols - 1) * PANE_GAP, rows * height + (rows - 1) * PANE_GAP,
                        BufferedImage.TYPE_INT_RGB);
                Graphics2D g = img.createGraphics();
                // the panes apart, as on screen: black backgrounds side by side would read as one image
                g.setColor(new java.awt.Color(PANE_GAP_RGB));
                g.fillRect(0, 0, img.getWidth(), img.getHeight());
                g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
                g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 14));
                for (int i = 0; i < shots.size(); i++) {
                    int x = (i % cols) * (width + PANE_GAP);
                    int y = (i / cols) * (height + PANE_GAP);
                    PaneShot shot = shots.get(i);
                    VolumeView.ShownFrame f = shot.frame();
                    // the pane's own cell black, as its view is, whether its frame fills it or it has none
                    g.setColor(java.awt.Color.BLACK);
                    g.fillRect(x, y, width, height);
                    if (f != null) {
                        RenderResult r = shot.current() || shot.scene() == null ? f.result()
                                : shot.pane().controller.renderStill(shot.scene(), shot.settings(), f, f.result().width(), f.result().height());
                        g.drawImage(Png.image(r), x, y, null);
                        if (shot.legend() != null) {
                            shot.legend().draw(g, x, y, r.width(), r.height());
                        }
                    }
                    if (shot.label() != null) {
                        VolumeView.drawLabel(g, shot.label(), x, y);
                    }
                }
                g.dispose();
                Png.write(img, out);
                return null;
            }

            @Override
            protected void done() {
                finish(this, out);
            }
        };
        worker.execute();
        return worker;
    }

    private void finish(SwingWorker<Void, Void> w, Path out) {
        try {
            w.get();
            status.accept("Saved " + out);
        } catch (Exception e) {
            Throwable c = e instanceof ExecutionException ? e.getCause() : e;
            status.accept("Could not save " + out.getFileName());
            MainWindow.reportError(parent, "Save image", c.getMessage());
        }
    }

    /** The projection for another aspect ratio, same vertical field of view. */
    static double[] rescaleProjection(double[] p, double oldAspect, double newAspect) {
        double[] q = p.clone();
        q[0] = p[0] * oldAspect / newAspect;
        return q;
    }

    /**
     * {width, height} from an answer such as "1024 x 768", "1024x768", "1024*768", "1024, 768" or "1024" (square),
     * spaces around it allowed; null if it is none of these.
     */
    static int[] parseSize(String answer) {
        java.util.regex.Matcher m = SIZE.matcher(answer);
        if (!m.matches()) {
            return null;
        }
        try {
            int w = Integer.parseInt(m.group(1));
            return new int[] {w, m.group(2) != null ? Integer.parseInt(m.group(2)) : w};
        } catch (NumberFormatException e) {
            // more digits than an int holds
            return null;
        }
    }

    /** A width, and a height after x, *, a comma or spaces; spaces around allowed. */
    private static final java.util.regex.Pattern SIZE = java.util.regex.Pattern.compile("\\s*(\\d+)(?:(?:\\s*[xX*,]\\s*|\\s+)(\\d+))?\\s*");
}
