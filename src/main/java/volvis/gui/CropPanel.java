package volvis.gui;

import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import volvis.render.ClipPlane;
import volvis.render.CropBox;
import volvis.render.RenderSettings;

/**
 * The crop box (from and to, as fractions of each grid axis, as {@code --crop} takes them) and the
 * clipping plane (on or off, normal, offset from the volume's centre in world units, as {@code --clip}).
 * A value that would make the box empty or the normal zero is not taken: the field goes back to the
 * settings' value.
 */
final class CropPanel extends JPanel {
    private final ViewerState state;
    /** From and to on x, y and z: {x0, x1, y0, y1, z0, z1}. */
    final JSpinner[] crop = new JSpinner[6];
    final JButton reset = new JButton("Whole volume");
    final JCheckBox clip = new JCheckBox("Clipping plane: keep n·(p − centre) ≤ d");
    final JSpinner[] normal = new JSpinner[3];
    final JSpinner offset = new JSpinner(new SpinnerNumberModel(0.0, -1e9, 1e9, 1.0));
    private boolean updating;

    CropPanel(ViewerState state) {
        super(new GridBagLayout());
        this.state = state;
        GridBagConstraints c = new GridBagConstraints();
        c.insets = new Insets(1, 0, 1, 4);
        c.fill = GridBagConstraints.HORIZONTAL;
        c.gridy = 0;
        for (int a = 0; a < 3; a++) {
            c.gridx = 0;
            c.weightx = 0;
            add(new JLabel("xyz".charAt(a) + " from"), c);
            for (int e = 0; e < 2; e++) {
                JSpinner s = new JSpinner(new SpinnerNumberModel(e, 0.0, 1.0, 0.01));
                s.setName("crop-" + "xyz".charAt(a) + e);
                s.addChangeListener(ev -> apply());
                crop[2 * a + e] = s;
                c.gridx = 1 + 2 * e;
                c.weightx = 1;
                add(s, c);
            }
            c.gridx = 2;
            c.weightx = 0;
            add(new JLabel("to"), c);
            c.gridy++;
        }
        c.gridx = 0;
        c.gridwidth = 4;
        reset.setName("crop-reset");
        reset.addActionListener(e -> {
            problem.setText(" ");
            state.setSettings(state.settings().toBuilder().crop(CropBox.FULL).build());
        });
        add(reset, c);
        c.gridy++;
        clip.setName("clip");
        clip.addActionListener(e -> apply());
        add(clip, c);
        c.gridy++;
        c.gridwidth = 1;
        add(new JLabel("normal"), c);
        for (int a = 0; a < 3; a++) {
            normal[a] = new JSpinner(new SpinnerNumberModel(a == 0 ? 1.0 : 0.0, -1.0, 1.0, 0.1));
            normal[a].setName("clip-n" + "xyz".charAt(a));
            normal[a].addChangeListener(ev -> apply());
            c.gridx = 1 + a;
            c.weightx = 1;
            add(normal[a], c);
        }
        c.gridy++;
        c.gridx = 0;
        c.weightx = 0;
        add(new JLabel("offset d"), c);
        c.gridx = 1;
        c.gridwidth = 3;
        offset.setName("clip-d");
        ((JSpinner.DefaultEditor) offset.getEditor()).getTextField().setColumns(8);
        offset.addChangeListener(ev -> apply());
        add(offset, c);
        c.gridy++;
        c.gridx = 0;
        c.gridwidth = 4;
        problem.setName("crop-problem");
        problem.setForeground(new java.awt.Color(0xE0, 0x70, 0x60));
        add(problem, c);
        state.addListener(ch -> {
            if (ch == ViewerState.Change.SETTINGS || ch == ViewerState.Change.DATASET) {
                // another pane's settings, a new file, or the entry taken: the last refusal no longer applies
                problem.setText(" ");
                show(state.settings());
            }
        });
        show(state.settings());
    }

    /** Why the last entry was not taken (an empty box, a zero normal), or blank. */
    final JLabel problem = new JLabel(" ");
    /** The width the message wraps at, inside the side panel's width. */
    private static final int PROBLEM_WIDTH = 300;

    private static String escape(String t) {
        return t == null ? "" : t.replace("&", "&amp;").replace("<", "&lt;");
    }

    private static double value(JSpinner s) {
        return ((Number) s.getValue()).doubleValue();
    }

    private static void set(JSpinner s, double v) {
        if (value(s) != v) {
            s.setValue(v);
        }
    }

    private void show(RenderSettings s) {
        updating = true;
        try {
            for (int a = 0; a < 3; a++) {
                set(crop[2 * a], s.crop().lo(a));
                set(crop[2 * a + 1], s.crop().hi(a));
            }
            reset.setEnabled(!s.crop().isFull());
            ClipPlane p = s.clip();
            clip.setSelected(p.enabled());
            // the unit normal the settings hold is shown only when it is not what the fields already say
            double[] n = {value(normal[0]), value(normal[1]), value(normal[2])};
            double len = Math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            if (!(len > 0) || Math.abs(n[0] / len - p.nx()) + Math.abs(n[1] / len - p.ny()) + Math.abs(n[2] / len - p.nz()) > 1e-9) {
                set(normal[0], p.nx());
                set(normal[1], p.ny());
                set(normal[2], p.nz());
            }
            set(offset, p.d());
            if (state.dataset() != null) {
                double[] e = state.dataset().volume().extent();
                double diagonal = Math.sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
                ((SpinnerNumberModel) offset.getModel()).setStepSize(diagonal > 0 ? diagonal / 100 : 1);
            }
        } finally {
            updating = false;
        }
    }

    private void apply() {
        if (updating) {
            return;
        }
        RenderSettings s;
        try {
            s = state.settings().toBuilder()
                    .crop(new CropBox(value(crop[0]), value(crop[1]), value(crop[2]), value(crop[3]), value(crop[4]), value(crop[5])))
                    .clip(new ClipPlane(clip.isSelected(), value(normal[0]), value(normal[1]), value(normal[2]), value(offset))).build();
        } catch (IllegalArgumentException e) {
            // an empty box or a zero normal: keep the settings, show them, and say why the entry was not taken
            show(state.settings());
            // wrapped at a set width, so that the label asks for the height of every line
            problem.setText("<html><body style='width: " + PROBLEM_WIDTH + "px'>Not taken: " + escape(e.getMessage()) + "</body></html>");
            // the reason lies below the fields: brought into view once laid out, so that the refusal is seen where it is made
            javax.swing.SwingUtilities.invokeLater(() -> problem.scrollRectToVisible(new java.awt.Rectangle(0, 0, problem.getWidth(),
                    problem.getHeight())));
            return;
        }
        problem.setText(" ");
        state.setSettings(s);
    }
}
