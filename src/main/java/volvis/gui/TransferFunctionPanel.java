package volvis.gui;

import java.awt.BorderLayout;
import java.awt.event.KeyEvent;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.swing.BorderFactory;
import javax.swing.BoxLayout;
import javax.swing.DefaultComboBoxModel;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.SwingWorker;
import volvis.io.PresetIO;
import volvis.tf.ControlPoint;
import volvis.tf.DefaultTransferFunctions;
import volvis.tf.Presets;
import volvis.tf.TransferFunction;

/**
 * The 1D transfer-function tab: the editor with a read-out of what lies under the cursor, the
 * selected point's numbers (disabled with none selected; a value outside its neighbours' or an
 * opacity outside [0, 1] is refused and shown red), the preset list naming what is shown ("Custom"
 * once edited), load and save, and undo and redo of the transfer function's own history.
 */
final class TransferFunctionPanel extends JPanel {
    static final String CUSTOM = "Custom";
    private final ViewerState state;
    final TransferFunctionView view;
    final NumberSpinner value = new NumberSpinner("tf-value", 6, 1);
    final NumberSpinner opacity = new NumberSpinner("tf-opacity", 6, 0.01);
    private final JButton colour = new JButton("Colour...");
    private final JButton delete = new JButton("Delete");
    final JLabel readout = new JLabel(" ");
    final JCheckBox log = new JCheckBox("Log histogram", true);
    private final List<String> presetNames = new ArrayList<>();
    private final DefaultComboBoxModel<String> presetModel = new DefaultComboBoxModel<>();
    final JComboBox<String> preset = new JComboBox<>(presetModel);
    private final JComboBox<String> zoom = new JComboBox<>();
    /** How the colours blend between the points (ParaView's Color Space). */
    final JComboBox<volvis.tf.ColourSpace> blend = new JComboBox<>(volvis.tf.ColourSpace.values());
    private boolean updating;
    /** The data's default or a CT preset being placed in the background; null when none is. */
    private SwingWorker<TransferFunction, Void> placing;

    TransferFunctionPanel(ViewerState state) {
        super(new BorderLayout(4, 4));
        this.state = state;
        setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        view = new TransferFunctionView(state);
        add(view, BorderLayout.CENTER);

        JPanel south = new JPanel();
        south.setLayout(new BoxLayout(south, BoxLayout.Y_AXIS));
        readout.setName("tf-readout");
        readout.setFont(readout.getFont().deriveFont(java.awt.Font.PLAIN, 11f));
        south.add(line(readout));

        value.setToolTipText(null);
        colour.setName("tf-colour");
        delete.setName("tf-delete");
        south.add(row(pair("Value", value), pair("Opacity", opacity)));
        zoom.setName("tf-opacity-zoom");
        for (double z : TransferFunctionView.OPACITY_ZOOMS) {
            zoom.addItem("0 to " + NumberSpinner.format(z));
        }
        zoom.setToolTipText("The opacity axis (also the mouse wheel over the axis)");
        south.add(row(colour, delete, pair("Opacity axis", zoom)));
        blend.setName("tf-colour-space");
        blend.setToolTipText("How the colours blend between the points, as ParaView's Color Space (Diverging: Moreland's)");
        blend.setRenderer(new javax.swing.DefaultListCellRenderer() {
            @Override
            public java.awt.Component getListCellRendererComponent(javax.swing.JList<?> list, Object value, int index,
                                                                   boolean isSelected, boolean cellHasFocus) {
                Object shown = value instanceof volvis.tf.ColourSpace c ? c.paraViewName() : value;
                return super.getListCellRendererComponent(list, shown, index, isSelected, cellHasFocus);
            }
        });
        blend.addActionListener(e -> {
            TransferFunction tf = tf();
            if (!updating && tf != null && blend.getSelectedItem() instanceof volvis.tf.ColourSpace c) {
                tf.setColourSpace(c);
            }
        });

        presetNames.add(DefaultTransferFunctions.NAME);
        presetNames.addAll(Presets.names());
        presetNames.addAll(volvis.tf.CtPresets.NAMES);
        presetNames.addAll(PresetIO.bundledNames());
        presetNames.forEach(presetModel::addElement);
        preset.setName("tf-preset");
        preset.setPrototypeDisplayValue(DefaultTransferFunctions.NAME);
        preset.setMaximumRowCount(12);
        preset.addActionListener(e -> {
            if (!updating) {
                applyPreset((String) preset.getSelectedItem());
            }
        });
        log.setName("tf-log");
        log.addActionListener(e -> view.setLogScale(log.isSelected()));
        south.add(row(pair("Preset", preset), pair("Blend", blend), log));

        JButton load = new JButton("Load...");
        load.setName("tf-load");
        load.setToolTipText("Load a ParaView JSON preset");
        load.addActionListener(e -> choosePreset());
        JButton save = new JButton("Save...");
        save.setName("tf-save");
        save.setToolTipText("Save as a ParaView JSON preset");
        save.addActionListener(e -> chooseSaveFile());
        undoButtons = new UndoKeys.Buttons("tf", () -> tf() != null ? tf().history() : null, () -> undo(), () -> redo(), view);
        south.add(row(load, save, new JLabel("ParaView JSON"), undoButtons.undo, undoButtons.redo));
        JLabel help = new JLabel("<html>Click: add a point · drag: move · double click: colour<br>"
                + "Right click or Delete: remove · wheel on the axis: zoom<br>Ctrl+Z, Ctrl+Shift+Z: undo, redo<br>"
                + "Keys: \u2190 \u2192 select · \u2191 \u2193 opacity · Shift+\u2190 \u2192 move · Insert: add</html>");
        help.setFont(help.getFont().deriveFont(java.awt.Font.PLAIN, 11f));
        south.add(row(help));
        add(south, BorderLayout.SOUTH);

        view.setSelectionListener(this::showSelection);
        view.setReadoutListener(readout::setText);
        view.setZoomListener(() -> {
            updating = true;
            try {
                // the arrows step by a hundredth of the axis shown
                opacity.setStep(view.opacityMax() / 100);
                for (int i = 0; i < TransferFunctionView.OPACITY_ZOOMS.length; i++) {
                    if (TransferFunctionView.OPACITY_ZOOMS[i] == view.opacityMax()) {
                        zoom.setSelectedIndex(i);
                    }
                }
            } finally {
                updating = false;
            }
        });
        zoom.addActionListener(e -> {
            if (!updating) {
                view.setOpacityMax(TransferFunctionView.OPACITY_ZOOMS[zoom.getSelectedIndex()]);
            }
        });
        value.addChangeListener(e -> applyValue());
        opacity.addChangeListener(e -> applyOpacity());
        colour.addActionListener(e -> view.chooseColour());
        delete.addActionListener(e -> view.deleteSelected());
        UndoKeys.install(this, this::undo, this::redo);
        state.addListener(ch -> {
            if (ch == ViewerState.Change.DATASET) {
                Dataset d = state.dataset();
                view.bind(d.transferFunction(), d.histogram(), d.field(),
                        TransferFunction.unitDistance(d.volume()) == 1 ? "world unit" : "voxel");
                showName();
            } else if (ch == ViewerState.Change.TRANSFER_FUNCTION) {
                showName();
            }
            // on every change: selecting another pane (an empty one says only SETTINGS) shows its own history
            undoButtons.show();
        });
        showSelection(-1);
    }

    /** Controls side by side, wrapping onto another line when the tab is narrow. */
    private JPanel row(JComponent... cs) {
        JPanel p = new JPanel(new WrapLayout(this));
        for (JComponent c : cs) {
            p.add(c);
        }
        p.setAlignmentX(LEFT_ALIGNMENT);
        return p;
    }

    /** A label and its control, kept together on one line when a row wraps. */
    private static JPanel pair(String label, JComponent c) {
        JPanel p = new JPanel();
        p.setLayout(new BoxLayout(p, BoxLayout.X_AXIS));
        JLabel l = new JLabel(label);
        l.setLabelFor(c);
        p.add(l);
        p.add(javax.swing.Box.createHorizontalStrut(4));
        p.add(c);
        return p;
    }

    /** A line as wide as the tab: a long text ends in "..." rather than running off the edge. */
    private static JPanel line(JComponent c) {
        JPanel p = new JPanel(new BorderLayout());
        p.setBorder(BorderFactory.createEmptyBorder(1, 4, 1, 4));
        p.add(c, BorderLayout.CENTER);
        p.setAlignmentX(LEFT_ALIGNMENT);
        return p;
    }

    private TransferFunction tf() {
        Dataset d = state.dataset();
        return d != null ? d.transferFunction() : null;
    }

    /** The preset list names what is shown: the preset's name, or "Custom" after an edit. */
    private void showName() {
        TransferFunction tf = tf();
        String name = tf == null || tf.name() == null ? CUSTOM : tf.name();
        updating = true;
        try {
            if (presetModel.getSize() > presetNames.size()) {
                presetModel.removeElementAt(0);
            }
            if (!presetNames.contains(name)) {
                presetModel.insertElementAt(name, 0);
            }
            presetModel.setSelectedItem(name);
            if (tf != null) {
                blend.setSelectedItem(tf.colourSpace());
            }
        } finally {
            updating = false;
        }
    }

    /** The name the preset list shows. */
    String shownName() {
        return (String) preset.getSelectedItem();
    }

    private void showSelection(int i) {
        updating = true;
        try {
            TransferFunction tf = tf();
            boolean has = tf != null && i >= 0 && i < tf.size();
            boolean moves = has && !view.pinned(i);
            value.setEnabled(moves);
            value.setToolTipText(has && !moves ? "The end points that span the data keep their values" : null);
            opacity.setEnabled(has);
            colour.setEnabled(has);
            delete.setEnabled(view.deletable(i));
            if (has) {
                ControlPoint p = tf.point(i);
                value.show(p.value());
                opacity.show(p.color().a());
                Dataset d = state.dataset();
                double span = d.histogram().max() - d.histogram().min();
                value.setStep(Axes.step(0, span > 0 ? span : 1, 200));
            } else {
                value.blank();
                opacity.blank();
            }
        } finally {
            updating = false;
        }
    }

    private void applyValue() {
        int i = view.selected();
        TransferFunction tf = tf();
        if (updating || tf == null || i < 0 || i >= tf.size() || view.pinned(i)) {
            return;
        }
        double v = value.number();
        double lo = i > 0 ? tf.point(i - 1).value() : Double.NEGATIVE_INFINITY;
        double hi = i < tf.size() - 1 ? tf.point(i + 1).value() : Double.POSITIVE_INFINITY;
        if (!(v > lo && v < hi) || !Double.isFinite(v)) {
            value.showError(i == 0 ? "Refused: the value must lie below the next point's " + NumberSpinner.format(hi)
                    : i == tf.size() - 1 ? "Refused: the value must lie above the previous point's " + NumberSpinner.format(lo)
                    : "Refused: the value must lie between the neighbouring points' " + NumberSpinner.format(lo)
                    + " and " + NumberSpinner.format(hi));
            return;
        }
        value.clearError();
        ControlPoint p = tf.point(i);
        tf.set(i, new ControlPoint(v, p.color()));
    }

    private void applyOpacity() {
        int i = view.selected();
        TransferFunction tf = tf();
        if (updating || tf == null || i < 0 || i >= tf.size()) {
            return;
        }
        double a = opacity.number();
        if (!(a >= 0 && a <= 1)) {
            opacity.showError("Refused: the opacity must lie between 0 and 1");
            return;
        }
        opacity.clearError();
        ControlPoint p = tf.point(i);
        tf.set(i, new ControlPoint(p.value(), p.color().withAlpha(a)));
    }

    /** Shows the preset {@code name} of the list (built-in, bundled, or the data's default). */
    void applyPreset(String name) {
        Dataset d = state.dataset();
        if (d == null || name == null || !presetNames.contains(name)) {
            return;
        }
        cancelPlacing(true);
        if (name.equals(DefaultTransferFunctions.NAME) || volvis.tf.CtPresets.NAMES.contains(name)) {
            place(name, d);
            return;
        }
        try {
            TransferFunction p;
            if (Presets.names().contains(name)) {
                // the stretchable presets span the histogram's range; the bundled ones hold absolute values
                p = Presets.create(name, d.histogram().min(), d.histogram().max());
            } else {
                p = PresetIO.read1D(name);
            }
            replace(p, name);
        } catch (java.io.IOException ex) {
            MainWindow.reportError(this, "Preset", ex.getMessage());
            showName();
        }
    }

    /**
     * The data's default and the CT presets are placed from the volume's values: a CT preset bins them afresh (a pass
     * over every voxel unless the volume's histogram holds one bin per integer, so for float data and integers over more
     * than 4096 values), and the default does so for such integers to ask whether they look like CT. Done in the
     * background; applied if the same function is still shown, unedited, and no other preset was chosen meanwhile.
     */
    private void place(String name, Dataset d) {
        TransferFunction target = d.transferFunction();
        List<ControlPoint> before = List.copyOf(target.points());
        volvis.tf.ColourSpace space = target.colourSpace();
        placing = new SwingWorker<>() {
            @Override
            protected TransferFunction doInBackground() {
                if (name.equals(DefaultTransferFunctions.NAME)) {
                    return DefaultTransferFunctions.forVolume(d.volume(), d.histogram(), TransferFunction.unitDistance(d.volume()));
                }
                // the soft-tissue and dense levels of this volume's histogram
                return volvis.tf.CtPresets.create(name, d.volume(), volvis.tf.CtPresets.TOP_OPACITY);
            }

            @Override
            protected void done() {
                if (placing != this) {
                    return;
                }
                placing = null;
                // dropped if another function is shown now (another field or file), or this one was edited meanwhile; a
                // new step of the same field (a play) keeps the function, which takes the preset as chosen
                if (isCancelled() || tf() != target || !before.equals(target.points()) || target.colourSpace() != space) {
                    showName();
                    return;
                }
                try {
                    replace(get(), name);
                } catch (InterruptedException | java.util.concurrent.ExecutionException e) {
                    MainWindow.reportError(TransferFunctionPanel.this, "Preset", name + ": " + e.getCause());
                    showName();
                }
            }
        };
        placing.execute();
    }

    /**
     * Drops a preset still being placed: another is chosen ({@code renamed}: the list already names it, and keeps that
     * while it is placed) or loaded (the list names what is shown again, in case the load is cancelled).
     */
    private void cancelPlacing(boolean renamed) {
        SwingWorker<TransferFunction, Void> w = placing;
        placing = null;
        if (w != null) {
            w.cancel(true);
            if (!renamed) {
                showName();
            }
        }
    }

    /** The placing of a preset from the data under way, or null (for tests). */
    SwingWorker<TransferFunction, Void> placing() {
        return placing;
    }

    /** A preset replaces the points as one step to undo; it counts as loaded, not as an unsaved edit. */
    private void replace(TransferFunction preset, String name) {
        TransferFunction tf = tf();
        view.select(-1);
        tf.setPoints(preset.points(), name, preset.colourSpace());
        tf.history().markSaved();
    }

    private void choosePreset() {
        Path f = JsonFileDialog.open(this, "Transfer-function presets");
        if (f != null) {
            loadPreset(f);
        }
    }

    /**
     * Loads the ParaView JSON preset {@code f}, named by its Name (asking which, when the file holds several); reports a
     * failure in a dialog.
     */
    void loadPreset(Path f) {
        if (tf() == null) {
            return;
        }
        cancelPlacing(false);
        try {
            List<String> names = PresetIO.names(f);
            TransferFunction p;
            if (names.size() > 1) {
                // as ParaView exports them, a file can hold many presets: the user picks one
                Object chosen = javax.swing.JOptionPane.showInputDialog(this,
                        f.getFileName() + " holds " + names.size() + " presets. Load which one?", "Load preset",
                        javax.swing.JOptionPane.QUESTION_MESSAGE, null, names.toArray(), names.get(0));
                if (chosen == null) {
                    return;
                }
                p = PresetIO.read1D(f, (String) chosen);
            } else {
                p = PresetIO.read1D(f);
            }
            replace(p, p.name());
            status.accept("Loaded the preset " + p.name() + " from " + f.getFileName());
        } catch (java.io.IOException ex) {
            MainWindow.reportError(this, "Cannot load preset", ex.getMessage());
        }
    }

    private void chooseSaveFile() {
        Dataset d = state.dataset();
        TransferFunction tf = tf();
        // the preset's own name where it has one, else the dataset's
        String proposed = tf != null && tf.name() != null && !tf.name().isBlank() && !DefaultTransferFunctions.NAME.equals(tf.name())
                ? tf.name() : d != null ? ImageSaver.baseName(d) + "-tf" : "transfer-function";
        Path f = JsonFileDialog.save(this, "Transfer-function presets", proposed);
        if (f != null) {
            savePreset(f);
        }
    }

    /** Told what a preset load or save did, for the status bar. */
    private java.util.function.Consumer<String> status = s -> { };

    void setStatus(java.util.function.Consumer<String> s) {
        status = s;
    }

    /** Saves the function shown as a ParaView JSON preset named for the file. */
    void savePreset(Path f) {
        TransferFunction tf = tf();
        if (tf == null) {
            return;
        }
        try {
            String name = f.getFileName().toString().replaceFirst("(?i)\\.json$", "");
            PresetIO.write1D(tf, name, f);
            // named as the preset it now is, as a load of the file would name it (not an edit to undo)
            tf.savedAs(name);
            showName();
            status.accept("Saved the transfer function as " + f);
        } catch (java.io.IOException ex) {
            MainWindow.reportError(this, "Cannot save preset", f + ": " + ex.getMessage());
        }
    }

    /** Undoes the last edit of the transfer function shown; false if there was none. */
    boolean undo() {
        return step(true);
    }

    boolean redo() {
        return step(false);
    }

    /** Undo and Redo, enabled only when the function shown has an edit to undo or redo. */
    final UndoKeys.Buttons undoButtons;

    private boolean step(boolean back) {
        TransferFunction tf = tf();
        if (tf == null) {
            return false;
        }
        int n = tf.size();
        int keep = view.selected();
        boolean done = back ? tf.history().undo() : tf.history().redo();
        // the same points, moved: the selection stays on its point; otherwise it would name another
        view.select(done && tf.size() == n ? keep : -1);
        return done;
    }

    /** True if the transfer function shown changed since it was created, loaded or saved. */
    boolean hasUnsavedEdits() {
        TransferFunction tf = tf();
        return tf != null && tf.hasUnsavedEdits();
    }

    long lastEdit() {
        TransferFunction tf = tf();
        return tf != null ? tf.history().lastEdit() : 0;
    }
}
