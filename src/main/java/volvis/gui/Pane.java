package volvis.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import javax.swing.BorderFactory;
import javax.swing.JPanel;
import javax.swing.SwingWorker;
import volvis.render.Isosurface;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.volume.Histogram;

/**
 * One view of the window: its own dataset, field, time step, settings and transfer functions, its
 * view and its render controller (on the window's shared scheduler). It remembers the transfer
 * functions of each field of the source it shows, so that switching tev, v02, tev gives back what
 * the user set for tev, and the field's histogram over all steps once it has been read.
 */
final class Pane {
    private static final Color SELECTED = new Color(0xE0, 0xA0, 0x30);
    private static final Color PLAIN = new Color(0x30, 0x30, 0x36);

    final ViewerState state = new ViewerState();
    final VolumeView view = new VolumeView();
    final RenderController controller;
    final JPanel component = new JPanel(new BorderLayout());
    private final Map<String, TransferFunction> tf1 = new HashMap<>();
    private final Map<String, TransferFunction2D> tf2 = new HashMap<>();
    private final Map<String, Histogram> overSteps = new HashMap<>();
    private volvis.io.Dataset source;
    SwingWorker<Dataset, Void> stepLoading;
    /** The read of every step for a field's histogram over all steps, while it runs; else null. */
    SwingWorker<Histogram, Void> histogramLoading;
    boolean viewDragging;
    /** The last file shown, to tell a new dataset (camera reset) from another field or step of the same one. */
    java.nio.file.Path lastFile;
    boolean everShown;
    /** The file and field ("FILE#FIELD") whose values the colour window was last set for: another one's starts from its data. */
    String windowFor;

    private volvis.volume.Volume awaited;
    private java.util.function.DoubleConsumer onFullFrame;
    private java.util.function.DoubleConsumer onUnshaded;
    /** The derivatives of the dataset shown last, to stop their computation when nothing shows them any more. */
    Derivatives derivatives;

    /**
     * Runs {@code action} with the render time once a full-quality frame of {@code v} is shown, and
     * {@code unshaded} (if not null) once a full frame is shown unshaded while its gradient is computed.
     * Event thread.
     */
    void onFullFrame(volvis.volume.Volume v, java.util.function.DoubleConsumer unshaded, java.util.function.DoubleConsumer action) {
        awaited = v;
        onFullFrame = action;
        onUnshaded = unshaded;
    }

    /** Called on the event thread for every frame shown. */
    void frameShown(RenderController.Stats s) {
        if (onUnshaded != null && !s.interactive() && s.awaitingGradient() && s.volume() == awaited) {
            java.util.function.DoubleConsumer a = onUnshaded;
            onUnshaded = null;
            a.accept(s.millis());
            return;
        }
        if (onFullFrame != null && !s.interactive() && !s.awaitingGradient() && s.volume() == awaited) {
            onUnshaded = null;
            java.util.function.DoubleConsumer a = onFullFrame;
            onFullFrame = null;
            awaited = null;
            a.accept(s.millis());
        }
    }

    Pane(FrameScheduler scheduler, int index) {
        controller = new RenderController(state, view, scheduler);
        view.setName(index == 0 ? "view" : "view-" + index);
        component.add(view, BorderLayout.CENTER);
        setSelected(false);
    }

    void setSelected(boolean on) {
        component.setBorder(BorderFactory.createLineBorder(on ? SELECTED : PLAIN, 2));
    }

    /** Notes the dataset shown: the transfer functions of its field are the field's from now on. */
    void remember(Dataset d) {
        boolean newSource = d.source() != source;
        boolean first = !remembered;
        remembered = true;
        if (newSource) {
            // another file: what was still being read of the last one would land over this one
            cancelReads();
            source = d.source();
            tf1.clear();
            tf2.clear();
            overSteps.clear();
            surfaces.clear();
        } else if (lastField != null && !lastField.equals(d.field())) {
            surfaces.put(lastField, state.settings().isosurfaces());
        }
        // isovalues are the field's, as its transfer functions are: another file or field starts from its own (the
        // data's default, or what the user set for that field before); a new pane keeps the surfaces it was given
        if (!first && (newSource || !d.field().equals(lastField))) {
            List<Isosurface> own = surfaces.getOrDefault(d.field(), List.of());
            if (!own.equals(state.settings().isosurfaces())) {
                state.setSettings(state.settings().toBuilder().isosurfaces(own).build());
            }
        }
        // another file starts uncut: a crop box or a clipping plane (whose offset is in the last file's world units) set
        // for the last one would hide part of this one with nothing in the view to say why; a new pane keeps its copy's
        if (!first && newSource) {
            volvis.render.RenderSettings s = state.settings();
            volvis.render.ClipPlane c = s.clip();
            if (c.enabled() || !s.crop().isFull()) {
                state.setSettings(s.toBuilder().crop(volvis.render.CropBox.FULL)
                        .clip(new volvis.render.ClipPlane(false, c.nx(), c.ny(), c.nz(), 0)).build());
            }
        }
        lastField = d.field();
        tf1.put(d.field(), d.transferFunction());
        tf2.put(d.field(), d.transferFunction2D());
        view.setLabel(d.label());
    }

    /** Per field of the source shown, the isosurfaces set for it when another field was chosen. */
    private final Map<String, List<Isosurface>> surfaces = new HashMap<>();
    private String lastField;
    private boolean remembered;

    /** True if a transfer function of any field this pane has shown was edited since it was made, loaded or saved. */
    boolean hasUnsavedEdits() {
        return losesUnsavedEdits(List.of());
    }

    /**
     * True if a transfer function this pane has shown was edited and is not also held by one of {@code staying} (a
     * linked function lives on there): what closing this pane would lose.
     */
    boolean losesUnsavedEdits(java.util.Collection<Pane> staying) {
        for (TransferFunction t : tf1.values()) {
            if (t.hasUnsavedEdits() && staying.stream().noneMatch(q -> q.tf1.containsValue(t))) {
                return true;
            }
        }
        for (TransferFunction2D t : tf2.values()) {
            if (t.hasUnsavedEdits() && staying.stream().noneMatch(q -> q.tf2.containsValue(t))) {
                return true;
            }
        }
        return false;
    }

    TransferFunction transferFunction(String field) {
        return tf1.get(field);
    }

    TransferFunction2D transferFunction2D(String field) {
        return tf2.get(field);
    }

    Histogram overSteps(String field) {
        return overSteps.get(field);
    }

    /** Keeps {@code h} as the histogram over all steps of {@code field} of {@code of}, if the pane still shows {@code of}. */
    void setOverSteps(volvis.io.Dataset of, String field, Histogram h) {
        if (of == source) {
            overSteps.put(field, h);
        }
    }

    /** Stops the pane's reads of steps (a step to show, every step for a histogram): what they read is not wanted any more. */
    void cancelReads() {
        if (stepLoading != null) {
            stepLoading.cancel(true);
            stepLoading = null;
        }
        cancelHistogramRead();
    }

    /** Stops the read of every step for a histogram, if one runs; true if one did. */
    boolean cancelHistogramRead() {
        if (histogramLoading == null) {
            return false;
        }
        histogramLoading.cancel(true);
        histogramLoading = null;
        return true;
    }
}
