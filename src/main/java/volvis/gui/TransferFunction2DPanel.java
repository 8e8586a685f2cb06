package volvis.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.FlowLayout;
import java.awt.GridLayout;
import java.nio.file.Path;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JColorChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import volvis.io.PresetIO;
import volvis.tf.TransferFunction2D;
import volvis.tf.TriangleWidget;

/** The 2D transfer-function tab: the editor, the selected widget's numbers, add, remove, load and save. */
final class TransferFunction2DPanel extends JPanel {
    private final ViewerState state;
    final TransferFunction2DView view;
    private final JLabel which = new JLabel("no widget");
    private final JSpinner base = new JSpinner(new SpinnerNumberModel(0.0, -1e12, 1e12, 1.0));
    private final JSpinner radius = new JSpinner(new SpinnerNumberModel(1.0, 1e-9, 1e12, 0.1));
    private final JSlider opacity = new JSlider(0, 100, 50);
    private final JButton colour = new JButton("Colour...");
    private final JButton remove = new JButton("Remove");
    private boolean updating;

    TransferFunction2DPanel(ViewerState state) {
        super(new BorderLayout(4, 4));
        this.state = state;
        setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        view = new TransferFunction2DView(state);
        add(view, BorderLayout.CENTER);
        JPanel south = new JPanel(new GridLayout(0, 1, 2, 2));
        JPanel numbers = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
        numbers.add(which);
        numbers.add(new JLabel("Intensity"));
        base.setPreferredSize(new java.awt.Dimension(90, base.getPreferredSize().height));
        numbers.add(base);
        numbers.add(new JLabel("Radius"));
        radius.setPreferredSize(new java.awt.Dimension(80, radius.getPreferredSize().height));
        numbers.add(radius);
        south.add(numbers);
        JPanel look = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
        look.add(new JLabel("Opacity"));
        opacity.setName("tf2d-opacity");
        look.add(opacity);
        look.add(colour);
        south.add(look);
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
        JButton add = new JButton("Add widget");
        add.setName("tf2d-add");
        add.addActionListener(e -> addWidget());
        buttons.add(add);
        remove.setName("tf2d-remove");
        remove.addActionListener(e -> {
            int i = view.selected();
            if (i >= 0) {
                view.select(-1);
                state.dataset().transferFunction2D().remove(i);
            }
        });
        buttons.add(remove);
        JButton load = new JButton("Load...");
        load.addActionListener(e -> load());
        JButton save = new JButton("Save...");
        save.addActionListener(e -> save());
        buttons.add(load);
        buttons.add(save);
        south.add(buttons);
        south.add(new JLabel("<html>Drag a base to move its intensity, a top corner to change its radius</html>"));
        add(south, BorderLayout.SOUTH);

        view.setSelectionListener(this::showSelection);
        base.addChangeListener(e -> applyFields());
        radius.addChangeListener(e -> applyFields());
        opacity.addChangeListener(e -> {
            if (!updating && opacity.getValueIsAdjusting() != state.isAdjusting()) {
                state.setAdjusting(opacity.getValueIsAdjusting());
            }
            applyFields();
        });
        colour.addActionListener(e -> chooseColour());
        state.addListener(ch -> {
            if (ch == ViewerState.Change.DATASET) {
                view.bind(state.dataset().transferFunction2D(), state.dataset().jointHistogram());
            }
        });
        showSelection(-1);
    }

    private TransferFunction2D tf() {
        return state.dataset().transferFunction2D();
    }

    private void addWidget() {
        Dataset d = state.dataset();
        if (d == null) {
            return;
        }
        double lo = d.volume().min();
        double hi = d.volume().max();
        double g = d.gradient().maxMagnitude() > 0 ? d.gradient().maxMagnitude() : 1;
        // a constant volume has no range: its widget still needs a positive radius
        double span = hi > lo ? hi - lo : 1;
        int i = tf().add(new TriangleWidget(lo + 0.5 * (hi - lo), 0.1 * span / g, 0.5, 1.0, 0.85, 0.6));
        view.select(i);
    }

    private void showSelection(int i) {
        updating = true;
        try {
            boolean has = state.dataset() != null && i >= 0 && i < tf().size();
            for (javax.swing.JComponent c : new javax.swing.JComponent[] {base, radius, opacity, colour, remove}) {
                c.setEnabled(has);
            }
            which.setText(has ? "Widget " + (i + 1) : "no widget");
            if (has) {
                TriangleWidget w = tf().widget(i);
                base.setValue(w.baseIntensity());
                radius.setValue(w.radius());
                opacity.setValue((int) Math.round(100 * w.opacity()));
                colour.setBackground(new Color((float) w.r(), (float) w.g(), (float) w.b()));
            }
        } finally {
            updating = false;
        }
    }

    private void applyFields() {
        int i = view.selected();
        if (updating || i < 0 || state.dataset() == null) {
            return;
        }
        TriangleWidget w = tf().widget(i);
        tf().set(i, new TriangleWidget(((Number) base.getValue()).doubleValue(), ((Number) radius.getValue()).doubleValue(),
                opacity.getValue() / 100.0, w.r(), w.g(), w.b()));
    }

    private void chooseColour() {
        int i = view.selected();
        if (i < 0) {
            return;
        }
        TriangleWidget w = tf().widget(i);
        Color c = JColorChooser.showDialog(this, "Colour of the widget", new Color((float) w.r(), (float) w.g(), (float) w.b()));
        if (c != null) {
            float[] rgb = c.getRGBColorComponents(null);
            tf().set(i, w.withColor(rgb[0], rgb[1], rgb[2]));
            showSelection(i);
        }
    }

    private void load() {
        Path f = JsonFileDialog.open(this, "2D transfer functions");
        if (f == null || state.dataset() == null) {
            return;
        }
        try {
            tf().setWidgets(PresetIO.read2D(f));
            view.select(tf().size() > 0 ? 0 : -1);
        } catch (java.io.IOException ex) {
            MainWindow.reportError(this, "Cannot load 2D transfer function", ex.getMessage());
        }
    }

    private void save() {
        Path f = JsonFileDialog.save(this, "2D transfer functions");
        if (f == null || state.dataset() == null) {
            return;
        }
        try {
            PresetIO.write2D(tf().widgets(), f);
        } catch (java.io.IOException ex) {
            MainWindow.reportError(this, "Cannot save 2D transfer function", f + ": " + ex.getMessage());
        }
    }

}
