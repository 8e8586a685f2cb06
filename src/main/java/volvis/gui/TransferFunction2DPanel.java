package volvis.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.nio.file.Path;
import java.util.List;
import javax.swing.BorderFactory;
import javax.swing.BoxLayout;
import javax.swing.JButton;
import javax.swing.JColorChooser;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;
import volvis.io.PresetIO;
import volvis.tf.TransferFunction2D;
import volvis.tf.TriangleWidget;

/**
 * The 2D transfer-function tab: the editor with a read-out under the cursor, the selected widget's
 * intensity, radius and opacity (disabled with none selected; an intensity outside the data's range,
 * a radius not above 0 or an opacity outside [0, 1] is refused and shown red), add, remove, load,
 * save, and undo and redo of the transfer function's own history.
 */
final class TransferFunction2DPanel extends JPanel {
    private static final int SLIDER_STEPS = 1000;
    private final ViewerState state;
    final TransferFunction2DView view;
    private final JLabel which = new JLabel("no widget");
    final NumberSpinner base = new NumberSpinner("tf2d-intensity", 6, 1);
    final NumberSpinner radius = new NumberSpinner("tf2d-radius", 6, 0.1);
    final NumberSpinner opacity = new NumberSpinner("tf2d-opacity-value", 6, 0.01);
    private final JSlider opacitySlider = new JSlider(0, SLIDER_STEPS, SLIDER_STEPS / 2);
    private final JButton colour = new JButton("Colour...");
    private final JButton remove = new JButton("Remove");
    final JLabel readout = new JLabel(" ");
    private boolean updating;
    private boolean sliding;

    TransferFunction2DPanel(ViewerState state) {
        super(new BorderLayout(4, 4));
        this.state = state;
        setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        view = new TransferFunction2DView(state);
        add(view, BorderLayout.CENTER);
        JPanel south = new JPanel();
        south.setLayout(new BoxLayout(south, BoxLayout.Y_AXIS));
        readout.setName("tf2d-readout");
        readout.setFont(readout.getFont().deriveFont(java.awt.Font.PLAIN, 11f));
        south.add(line(readout));
        which.setName("tf2d-which");
        radius.setToolTipText(null);
        south.add(row(which, pair("Intensity", base), pair("Radius", radius)));
        opacitySlider.setName("tf2d-opacity");
        opacitySlider.setPreferredSize(new java.awt.Dimension(110, opacitySlider.getPreferredSize().height));
        colour.setName("tf2d-colour");
        south.add(row(pair("Opacity", opacity), opacitySlider, colour));
        JButton add = new JButton("Add");
        add.setName("tf2d-add");
        add.setToolTipText("Add a widget in the middle of the value range");
        add.addActionListener(e -> addWidget());
        remove.setName("tf2d-remove");
        remove.addActionListener(e -> {
            int i = view.selected();
            if (i >= 0) {
                view.select(-1);
                tf().remove(i);
            }
        });
        JButton load = new JButton("Load...");
        load.setName("tf2d-load");
        load.addActionListener(e -> chooseLoadFile());
        JButton save = new JButton("Save...");
        save.setName("tf2d-save");
        save.addActionListener(e -> chooseSaveFile());
        undoButtons = new UndoKeys.Buttons("tf2d", () -> tf() != null ? tf().history() : null, () -> undo(), () -> redo(), view);
        south.add(row(add, remove, load, save, undoButtons.undo, undoButtons.redo));
        JLabel help = new JLabel("<html>Drag a base to move its intensity, a top corner<br>"
                + "to change its radius · Ctrl+Z, Ctrl+Shift+Z: undo, redo<br>"
                + "Keys: \u2190 \u2192 select · Shift+\u2190 \u2192 move<br>\u2191 \u2193 opacity · Page Up, Down: width</html>");
        help.setFont(help.getFont().deriveFont(java.awt.Font.PLAIN, 11f));
        south.add(row(help));
        add(south, BorderLayout.SOUTH);

        view.setSelectionListener(this::showSelection);
        view.setReadoutListener(readout::setText);
        base.addChangeListener(e -> applyBase());
        radius.addChangeListener(e -> applyRadius());
        opacity.addChangeListener(e -> {
            if (!updating) {
                applyOpacity(opacity.number(), true);
            }
        });
        opacitySlider.addChangeListener(e -> {
            if (updating || tf() == null) {
                return;
            }
            boolean adjusting = opacitySlider.getValueIsAdjusting();
            if (adjusting && !sliding) {
                // one slide is one step to undo
                sliding = true;
                tf().history().beginEdit();
                state.setAdjusting(true);
            }
            applyOpacity(opacitySlider.getValue() / (double) SLIDER_STEPS, false);
            if (!adjusting && sliding) {
                sliding = false;
                tf().history().endEdit();
                state.setAdjusting(false);
                undoButtons.show();
            }
        });
        colour.addActionListener(e -> chooseColour());
        UndoKeys.install(this, this::undo, this::redo);
        state.addListener(ch -> {
            if (ch == ViewerState.Change.DATASET || ch == ViewerState.Change.GRADIENT) {
                Dataset d = state.dataset();
                view.bind(d.transferFunction2D(), d.jointHistogram(), d.field());
                askForGradient();
            }
            // on every change: selecting another pane (an empty one says only SETTINGS) shows its own history
            undoButtons.show();
        });
        // the editor's histogram needs the gradient: the tab asks for it when it is opened
        addHierarchyListener(e -> {
            if ((e.getChangeFlags() & java.awt.event.HierarchyEvent.SHOWING_CHANGED) != 0 && isShowing()) {
                askForGradient();
            }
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

    /** If the editor is on screen without its histogram: starts the gradient, or says why there is none. */
    private void askForGradient() {
        Dataset d = state.dataset();
        if (d == null || d.jointHistogram() != null || !isShowing()) {
            return;
        }
        Derivatives dv = d.derivatives();
        if (dv.failure() != null) {
            view.setWaitingText("No 2D histogram: " + dv.failure());
            return;
        }
        view.setWaitingText("Computing the gradient for the 2D histogram...");
        dv.request(d.title(), this, () -> {
            if (state.dataset() != null && state.dataset().derivatives() == dv) {
                state.gradientChanged();
            }
        });
    }

    private TransferFunction2D tf() {
        Dataset d = state.dataset();
        return d != null ? d.transferFunction2D() : null;
    }

    private void addWidget() {
        Dataset d = state.dataset();
        if (d == null) {
            return;
        }
        double lo = d.volume().min();
        double hi = d.volume().max();
        double[] s = d.volume().spacing();
        // before the gradient is known, the steepest a field of this range can be on this grid
        double g = d.gradient() != null ? d.gradient().maxMagnitude() : (hi - lo) / Math.min(s[0], Math.min(s[1], s[2]));
        g = g > 0 ? g : 1;
        // a constant volume has no range: its widget still needs a positive radius
        double span = hi > lo ? hi - lo : 1;
        int i = tf().add(new TriangleWidget(lo + 0.5 * (hi - lo), 0.1 * span / g, 0.5, 1.0, 0.85, 0.6));
        view.select(i);
    }

    private void showSelection(int i) {
        updating = true;
        try {
            TransferFunction2D tf = tf();
            boolean has = tf != null && i >= 0 && i < tf.size();
            for (JComponent c : new JComponent[] {base, radius, opacity, opacitySlider, colour, remove}) {
                c.setEnabled(has);
            }
            which.setText(has ? "Widget " + (i + 1) : "No widget");
            if (has) {
                TriangleWidget w = tf.widget(i);
                base.show(w.baseIntensity());
                radius.show(w.radius());
                opacity.show(w.opacity());
                if (!sliding) {
                    opacitySlider.setValue((int) Math.round(SLIDER_STEPS * w.opacity()));
                }
                colour.setBackground(new Color((float) w.r(), (float) w.g(), (float) w.b()));
                // the label stays readable on the widget's colour
                colour.setForeground(0.3 * w.r() + 0.59 * w.g() + 0.11 * w.b() > 0.5 ? Color.BLACK : Color.WHITE);
                double[] range = range();
                base.setStep(Axes.step(0, range[1] - range[0] > 0 ? range[1] - range[0] : 1, 200));
                radius.setStep(Math.pow(10, Math.floor(Math.log10(w.radius()))) / 10);
            } else {
                base.blank();
                radius.blank();
                opacity.blank();
            }
        } finally {
            updating = false;
        }
    }

    /** The values the editor's axis spans: the data's range. */
    private double[] range() {
        Dataset d = state.dataset();
        if (d.jointHistogram() == null) {
            return new double[] {d.volume().min(), d.volume().max()};
        }
        return new double[] {d.jointHistogram().minValue(), d.jointHistogram().maxValue()};
    }

    private TriangleWidget selectedWidget() {
        int i = view.selected();
        TransferFunction2D tf = tf();
        return updating || tf == null || i < 0 || i >= tf.size() ? null : tf.widget(i);
    }

    private void applyBase() {
        TriangleWidget w = selectedWidget();
        if (w == null) {
            return;
        }
        double v = base.number();
        double[] r = range();
        if (!(v >= r[0] && v <= r[1])) {
            base.showError("Refused: the intensity must lie in the data's range, " + NumberSpinner.format(r[0]) + " to "
                    + NumberSpinner.format(r[1]));
            return;
        }
        base.clearError();
        tf().set(view.selected(), w.withBase(v));
    }

    private void applyRadius() {
        TriangleWidget w = selectedWidget();
        if (w == null) {
            return;
        }
        double r = radius.number();
        if (!(r > 0) || Double.isInfinite(r)) {
            radius.showError("Refused: the radius must be greater than 0");
            return;
        }
        radius.clearError();
        tf().set(view.selected(), w.withRadius(r));
    }

    private void applyOpacity(double a, boolean typed) {
        TriangleWidget w = selectedWidget();
        if (w == null) {
            return;
        }
        if (!(a >= 0 && a <= 1)) {
            opacity.showError("Refused: the opacity must lie between 0 and 1");
            return;
        }
        opacity.clearError();
        if (typed) {
            updating = true;
            try {
                opacitySlider.setValue((int) Math.round(SLIDER_STEPS * a));
            } finally {
                updating = false;
            }
        }
        tf().set(view.selected(), w.withOpacity(a));
    }

    private void chooseColour() {
        TriangleWidget w = selectedWidget();
        if (w == null) {
            return;
        }
        int i = view.selected();
        Color c = JColorChooser.showDialog(this, "Colour of the widget", new Color((float) w.r(), (float) w.g(), (float) w.b()));
        if (c != null && i < tf().size()) {
            float[] rgb = c.getRGBColorComponents(null);
            tf().set(i, tf().widget(i).withColor(rgb[0], rgb[1], rgb[2]));
        }
    }

    private void chooseLoadFile() {
        Path f = JsonFileDialog.open(this, "2D transfer functions");
        if (f != null) {
            load(f);
        }
    }

    /** Loads the widgets of {@code f} as one step to undo; reports a failure in a dialog. */
    void load(Path f) {
        TransferFunction2D tf = tf();
        if (tf == null) {
            return;
        }
        try {
            List<TriangleWidget> ws = PresetIO.read2D(f);
            view.select(-1);
            tf.setWidgets(ws);
            tf.history().markSaved();
            view.select(tf.size() > 0 ? 0 : -1);
            status.accept("Loaded " + ws.size() + (ws.size() == 1 ? " widget" : " widgets") + " from " + f.getFileName());
        } catch (java.io.IOException ex) {
            MainWindow.reportError(this, "Cannot load 2D transfer function", ex.getMessage());
        }
    }

    private void chooseSaveFile() {
        Dataset d = state.dataset();
        Path f = JsonFileDialog.save(this, "2D transfer functions", d != null ? ImageSaver.baseName(d) + "-tf2d" : "tf2d");
        if (f != null) {
            save(f);
        }
    }

    /** Told what a load or save did, for the status bar. */
    private java.util.function.Consumer<String> status = s -> { };

    void setStatus(java.util.function.Consumer<String> s) {
        status = s;
    }

    void save(Path f) {
        TransferFunction2D tf = tf();
        if (tf == null) {
            return;
        }
        try {
            PresetIO.write2D(tf.widgets(), f);
            tf.history().markSaved();
            status.accept("Saved the 2D transfer function as " + f);
        } catch (java.io.IOException ex) {
            MainWindow.reportError(this, "Cannot save 2D transfer function", f + ": " + ex.getMessage());
        }
    }

    boolean undo() {
        return step(true);
    }

    boolean redo() {
        return step(false);
    }

    /** Undo and Redo, enabled only when the function shown has an edit to undo or redo. */
    final UndoKeys.Buttons undoButtons;

    private boolean step(boolean back) {
        TransferFunction2D tf = tf();
        if (tf == null) {
            return false;
        }
        int n = tf.size();
        int keep = view.selected();
        boolean done = back ? tf.history().undo() : tf.history().redo();
        view.select(done && tf.size() == n ? keep : -1);
        return done;
    }

    /** True if the 2D transfer function shown changed since it was created, loaded or saved. */
    boolean hasUnsavedEdits() {
        TransferFunction2D tf = tf();
        return tf != null && tf.hasUnsavedEdits();
    }

    long lastEdit() {
        TransferFunction2D tf = tf();
        return tf != null ? tf.history().lastEdit() : 0;
    }
}
