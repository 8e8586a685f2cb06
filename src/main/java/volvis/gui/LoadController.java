package volvis.gui;

import java.io.InterruptedIOException;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ExecutionException;
import java.util.function.Consumer;
import javax.swing.SwingWorker;

/**
 * Opens files into panes in the background: progress and Cancel on the Load tab, errors in a dialog
 * with the pane's old dataset kept, and the status "loaded" (with the read and derive times) only
 * once the new image is on screen. One load at a time; a new one cancels the last.
 */
final class LoadController {
    /** What the controller tells the window. */
    interface Host {
        void status(String text);

        void loaded(Path file);

        /** A dataset was shown in {@code pane} by a load (a file, or the built-in phantom). */
        default void shown(Pane pane) {
        }

        void error(String title, String message);

        /** {@code file} could not be opened, and is not there (deleted or moved since it was listed). */
        default void missing(Path file) {
        }
    }

    private final LoadPanel panel;
    private final Host host;
    private SwingWorker<Dataset, Void> loading;
    /** The pane the current load opens into. */
    private Pane target;

    LoadController(LoadPanel panel, Host host) {
        this.panel = panel;
        this.host = host;
        panel.onCancel(this::cancel);
    }

    boolean isLoading() {
        return loading != null && !loading.isDone();
    }

    void cancel() {
        if (loading != null) {
            loading.cancel(true);
        }
    }

    /**
     * The load under way opens into {@code instead} if it was for {@code gone}, a pane that was removed; unless that
     * pane has unsaved transfer-function edits, which the file would replace without the question Open asks: then the
     * load is cancelled, and the status says why.
     */
    void paneRemoved(Pane gone, Pane instead) {
        if (target != gone || !isLoading()) {
            return;
        }
        if (instead.hasUnsavedEdits()) {
            target = null;
            cancel();
            host.status("Loading cancelled: its pane was closed, and the pane left has unsaved edits");
        } else {
            target = instead;
        }
    }

    /** Loads {@code file} (the built-in phantom when null) into {@code into}. */
    void load(Path file, Pane into) {
        cancel();
        target = into;
        String what = file != null ? file.getFileName().toString() : "the built-in head phantom";
        host.status("Loading " + what + "...");
        panel.showProgress("Loading " + what, 0);
        long start = System.nanoTime();
        long[] readDone = {0};
        SwingWorker<Dataset, Void> worker = new SwingWorker<>() {
            @Override
            protected Dataset doInBackground() throws Exception {
                Consumer<Double> p = f -> {
                    // DatasetLoader reports 0.9 once the values are read; the rest is the histogram and default transfer functions
                    if (f >= 0.9 && readDone[0] == 0) {
                        readDone[0] = System.nanoTime();
                    }
                    setProgress((int) (100 * Math.min(1, f)));
                };
                return file != null ? DatasetLoader.load(file, p::accept) : DatasetLoader.defaultDataset(p::accept);
            }

            @Override
            protected void done() {
                if (loading != this) {
                    return;
                }
                try {
                    finish();
                } finally {
                    if (loading == this) {
                        // a load done keeps nothing: its result (the volume, its source's cache, its gradient) stays alive only
                        // while a pane shows it, not after the pane is closed or has gone on to another step
                        loading = null;
                        LoadController.this.target = null;
                    }
                }
            }

            private void finish() {
                panel.showIdle();
                // read now: the pane it was for may have been removed meanwhile (paneRemoved)
                Pane target = LoadController.this.target;
                if (target == null) {
                    // cancelled when its pane was closed (paneRemoved said so)
                    return;
                }
                String keep = current(target);
                try {
                    Dataset d = get();
                    long end = System.nanoTime();
                    double read = (readDone[0] != 0 ? readDone[0] - start : end - start) / 1e9;
                    double derive = readDone[0] != 0 ? (end - readDone[0]) / 1e9 : 0;
                    host.status("Rendering " + d.title() + "...");
                    // "loaded" once the new image is on screen, not before; "shown unshaded" first if its gradient is computed after;
                    // what the user must know first, the times last, where a narrow window cuts the text (its tooltip has it all)
                    String times = String.format(Locale.ROOT, "read %.2f s, histograms %.2f s", read, derive);
                    String empty = d.volume().nothingToDraw();
                    target.onFullFrame(d.volume(),
                            ms -> host.status(String.format(Locale.ROOT, "%s shown unshaded; computing the gradient... (%s, first frame %.0f ms)",
                                    d.title(), times, ms)),
                            ms -> host.status(String.format(Locale.ROOT, "%s loaded%s (%s%s, first frame %.0f ms)%s", d.title(),
                                    empty != null ? "; " + empty.substring(0, empty.indexOf(':')) : "", times,
                                    d.derivatives().seconds() > 0 ? String.format(Locale.ROOT, ", gradient %.2f s", d.derivatives().seconds()) : "",
                                    ms, empty != null ? empty.substring(empty.indexOf(':')) : "")));
                    target.state.setDataset(d);
                    host.shown(target);
                    if (file != null) {
                        host.loaded(file);
                    }
                } catch (CancellationException e) {
                    host.status("Loading cancelled" + kept(keep));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                } catch (ExecutionException e) {
                    Throwable c = e.getCause();
                    if (c instanceof InterruptedIOException) {
                        host.status("Loading cancelled" + kept(keep));
                        return;
                    }
                    String msg = c instanceof OutOfMemoryError ? what + ": not enough memory (" + c.getMessage() + ")"
                            : (c.getMessage() != null ? c.getMessage() : c.toString());
                    host.status("Could not open " + what + kept(keep));
                    // known not to be there (not merely unreadable, or on a drive not mounted just now)
                    if (file != null && java.nio.file.Files.notExists(file)) {
                        host.missing(file);
                    }
                    host.error("Cannot open file", msg);
                }
            }
        };
        worker.addPropertyChangeListener(e -> {
            // progress events are coalesced and may arrive after done() has cleared the bar
            if ("progress".equals(e.getPropertyName()) && !worker.isDone()) {
                panel.showProgress("Loading " + what, (Integer) e.getNewValue() / 100.0);
            }
        });
        loading = worker;
        worker.execute();
    }

    private static String current(Pane p) {
        Dataset d = p.state.dataset();
        return d != null ? d.title() : null;
    }

    /** "; TITLE stays", or nothing where the pane showed nothing before (a bad file given at start-up). */
    private static String kept(String title) {
        return title != null ? "; " + title + " stays" : "";
    }
}
