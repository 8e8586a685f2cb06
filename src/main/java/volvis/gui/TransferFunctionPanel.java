package volvis.gui;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.GridLayout;
import java.nio.file.Path;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import volvis.io.PresetIO;
import volvis.tf.ControlPoint;
import volvis.tf.Presets;
import volvis.tf.TransferFunction;

/** The 1D transfer-function tab: the editor, the selected point's numbers, presets, load and save. */
final class TransferFunctionPanel extends JPanel {
    private final ViewerState state;
    final TransferFunctionView view;
    private final JSpinner value = new JSpinner(new SpinnerNumberModel(0.0, -1e12, 1e12, 1.0));
    private final JSpinner opacity = new JSpinner(new SpinnerNumberModel(0.0, 0.0, 1.0, 0.01));
    private final JButton colour = new JButton("Colour...");
    private final JButton delete = new JButton("Delete");
    private boolean updating;

    TransferFunctionPanel(ViewerState state) {
        super(new BorderLayout(4, 4));
        this.state = state;
        setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        view = new TransferFunctionView(state);
        add(view, BorderLayout.CENTER);

        JPanel south = new JPanel(new GridLayout(0, 1, 2, 2));
        JPanel point = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
        point.add(new JLabel("Value"));
        value.setName("tf-value");
        value.setPreferredSize(new java.awt.Dimension(90, value.getPreferredSize().height));
        point.add(value);
        point.add(new JLabel("Opacity"));
        opacity.setName("tf-opacity");
        point.add(opacity);
        point.add(colour);
        point.add(delete);
        south.add(point);

        JPanel presets = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
        java.util.List<String> names = new java.util.ArrayList<>(Presets.names());
        names.addAll(volvis.tf.CtPresets.NAMES);
        names.addAll(PresetIO.bundledNames());
        JComboBox<String> builtIn = new JComboBox<>(names.toArray(String[]::new));
        builtIn.setName("tf-preset");
        JButton apply = new JButton("Apply");
        apply.addActionListener(e -> {
            Dataset d = state.dataset();
            if (d != null) {
                String name = (String) builtIn.getSelectedItem();
                try {
                    // the stretchable presets span the volume's range; the bundled ones hold absolute values
                    TransferFunction p;
                    if (Presets.names().contains(name)) {
                        p = Presets.create(name, d.volume().min(), d.volume().max());
                    } else if (volvis.tf.CtPresets.NAMES.contains(name)) {
                        double unit = TransferFunction.unitDistance(d.volume());
                        p = volvis.tf.CtPresets.create(name, d.volume(), volvis.tf.CtPresets.TOP_OPACITY);
                    } else {
                        p = PresetIO.read1D(name);
                    }
                    d.transferFunction().setPoints(p.points());
                } catch (java.io.IOException ex) {
                    MainWindow.reportError(this, "Preset", ex.getMessage());
                }
            }
        });
        JCheckBox log = new JCheckBox("Log histogram", true);
        log.addActionListener(e -> view.setLogScale(log.isSelected()));
        presets.add(new JLabel("Preset"));
        presets.add(builtIn);
        presets.add(apply);
        presets.add(log);
        south.add(presets);

        JPanel files = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
        JButton load = new JButton("Load preset...");
        load.addActionListener(e -> loadPreset());
        JButton save = new JButton("Save preset...");
        save.addActionListener(e -> savePreset());
        files.add(load);
        files.add(save);
        files.add(new JLabel("ParaView JSON"));
        south.add(files);
        JLabel help = new JLabel("<html>Click: add a point · drag: move · right click or Delete: remove · double click: colour</html>");
        south.add(help);
        add(south, BorderLayout.SOUTH);

        view.setSelectionListener(this::showSelection);
        value.addChangeListener(e -> applyFields());
        opacity.addChangeListener(e -> applyFields());
        colour.addActionListener(e -> view.chooseColour());
        delete.addActionListener(e -> view.deleteSelected());
        state.addListener(ch -> {
            if (ch == ViewerState.Change.DATASET) {
                view.bind(state.dataset().transferFunction(), state.dataset().histogram());
            }
        });
        showSelection(-1);
    }

    private void showSelection(int i) {
        updating = true;
        try {
            boolean has = i >= 0 && state.dataset() != null;
            value.setEnabled(has && i > 0 && i < state.dataset().transferFunction().size() - 1);
            opacity.setEnabled(has);
            colour.setEnabled(has);
            delete.setEnabled(value.isEnabled());
            if (has) {
                ControlPoint p = state.dataset().transferFunction().point(i);
                value.setValue(p.value());
                opacity.setValue(p.color().a());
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
        TransferFunction tf = state.dataset().transferFunction();
        ControlPoint p = tf.point(i);
        double v = value.isEnabled() ? ((Number) value.getValue()).doubleValue() : p.value();
        double a = ((Number) opacity.getValue()).doubleValue();
        tf.set(i, new ControlPoint(v, p.color().withAlpha(a)));
        showSelection(i);
    }

    private void loadPreset() {
        Path f = JsonFileDialog.open(this, "Transfer-function presets");
        if (f == null || state.dataset() == null) {
            return;
        }
        try {
            state.dataset().transferFunction().setPoints(PresetIO.read1D(f).points());
        } catch (java.io.IOException ex) {
            MainWindow.reportError(this, "Cannot load preset", ex.getMessage());
        }
    }

    private void savePreset() {
        Path f = JsonFileDialog.save(this, "Transfer-function presets");
        if (f == null || state.dataset() == null) {
            return;
        }
        try {
            String name = f.getFileName().toString().replaceFirst("\\.json$", "");
            PresetIO.write1D(state.dataset().transferFunction(), name, f);
        } catch (java.io.IOException ex) {
            MainWindow.reportError(this, "Cannot save preset", f + ": " + ex.getMessage());
        }
    }

}
