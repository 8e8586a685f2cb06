package volvis.gui;

import java.awt.Color;
import java.awt.FlowLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import javax.swing.DefaultListModel;
import javax.swing.JButton;
import javax.swing.JColorChooser;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.ListSelectionModel;
import javax.swing.SpinnerNumberModel;
import volvis.render.Isosurface;
import volvis.render.RenderSettings;

/**
 * The isosurface mode's surfaces: a list, and the value, colour and opacity of the one selected; Add puts a
 * new surface halfway between the selected one and the volume's maximum, Remove drops the selected one
 * (the last one stays). While the settings hold no surface, the list shows the renderer's default (one
 * at the middle of the value range), which the first edit makes explicit.
 */
final class IsosurfacePanel extends JPanel {
    private final ViewerState state;
    final JList<Isosurface> list = new JList<>(new DefaultListModel<>());
    final JSpinner value = new JSpinner(new SpinnerNumberModel(0.0, -Double.MAX_VALUE, Double.MAX_VALUE, 1.0));
    final JButton colour = new JButton("Colour...");
    final JSpinner opacity = new JSpinner(new SpinnerNumberModel(1.0, 0.0, 1.0, 0.05));
    final JButton add = new JButton("Add");
    final JButton remove = new JButton("Remove");
    private boolean updating;

    IsosurfacePanel(ViewerState state) {
        super(new GridBagLayout());
        this.state = state;
        list.setName("iso-list");
        value.setName("iso-value");
        colour.setName("iso-colour");
        opacity.setName("iso-opacity");
        add.setName("iso-add");
        remove.setName("iso-remove");
        // the model's unbounded range would otherwise size the field for Double.MAX_VALUE's digits
        ((JSpinner.DefaultEditor) value.getEditor()).getTextField().setColumns(8);
        list.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        list.setVisibleRowCount(3);
        list.setCellRenderer(new javax.swing.DefaultListCellRenderer() {
            @Override
            public java.awt.Component getListCellRendererComponent(JList<?> l, Object v, int index, boolean sel, boolean focus) {
                super.getListCellRendererComponent(l, v, index, sel, focus);
                if (v instanceof Isosurface s) {
                    setText(String.format(Locale.ROOT, "%s   opacity %.2f", LoadPanel.num(s.value()), s.opacity()));
                    setIcon(new Swatch(colourOf(s)));
                }
                return this;
            }
        });
        GridBagConstraints c = new GridBagConstraints();
        c.gridx = 0;
        c.gridy = 0;
        c.gridwidth = 2;
        c.fill = GridBagConstraints.HORIZONTAL;
        c.weightx = 1;
        c.insets = new Insets(2, 0, 2, 0);
        add(new NestedScrollPane(list), c);
        c.gridwidth = 1;
        for (Object[] row : new Object[][] {{"Isovalue", value}, {"Opacity", opacity}}) {
            c.gridy++;
            c.gridx = 0;
            c.weightx = 0;
            add(new JLabel((String) row[0]), c);
            c.gridx = 1;
            c.weightx = 1;
            add((java.awt.Component) row[1], c);
        }
        c.gridx = 0;
        c.gridy++;
        c.gridwidth = 2;
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 0));
        buttons.add(colour);
        buttons.add(add);
        buttons.add(remove);
        add(buttons, c);
        list.addListSelectionListener(e -> {
            if (!updating && !e.getValueIsAdjusting()) {
                showSelected();
            }
        });
        value.addChangeListener(e -> edit(s -> s.withValue(((Number) value.getValue()).doubleValue())));
        opacity.addChangeListener(e -> edit(s -> new Isosurface(s.value(), s.red(), s.green(), s.blue(),
                ((Number) opacity.getValue()).doubleValue())));
        colour.addActionListener(e -> {
            Isosurface s = list.getSelectedValue();
            Color chosen = s == null ? null : JColorChooser.showDialog(this, "Isosurface colour", colourOf(s));
            if (chosen != null) {
                edit(x -> new Isosurface(x.value(), chosen.getRed() / 255.0, chosen.getGreen() / 255.0, chosen.getBlue() / 255.0,
                        x.opacity()));
            }
        });
        add.addActionListener(e -> addSurface());
        remove.addActionListener(e -> removeSurface());
        state.addListener(ch -> {
            if (ch == ViewerState.Change.SETTINGS || ch == ViewerState.Change.DATASET) {
                show(state.settings());
            }
        });
        show(state.settings());
    }

    private static Color colourOf(Isosurface s) {
        return new Color((float) s.red(), (float) s.green(), (float) s.blue());
    }

    /** The surfaces the renderer draws: the settings', or its default for the dataset shown. */
    private List<Isosurface> effective(RenderSettings s) {
        if (!s.isosurfaces().isEmpty() || state.dataset() == null) {
            return s.isosurfaces();
        }
        var v = state.dataset().volume();
        return List.of(Isosurface.at(0.5 * ((double) v.min() + v.max())));
    }

    private void show(RenderSettings s) {
        updating = true;
        try {
            int selected = Math.max(0, list.getSelectedIndex());
            DefaultListModel<Isosurface> m = (DefaultListModel<Isosurface>) list.getModel();
            List<Isosurface> now = effective(s);
            // rebuilt only when it changed: other settings changes leave the editor as it is
            if (!now.equals(java.util.Collections.list(m.elements()))) {
                m.clear();
                now.forEach(m::addElement);
            }
            if (!m.isEmpty() && list.getSelectedIndex() != Math.min(selected, m.size() - 1)) {
                list.setSelectedIndex(Math.min(selected, m.size() - 1));
            }
            if (state.dataset() != null) {
                var v = state.dataset().volume();
                double range = (double) v.max() - v.min();
                ((SpinnerNumberModel) value.getModel()).setStepSize(range > 0 ? range / 100 : 1);
            }
            showSelected();
        } finally {
            updating = false;
        }
    }

    private void showSelected() {
        boolean was = updating;
        updating = true;
        try {
            Isosurface s = list.getSelectedValue();
            value.setEnabled(s != null);
            opacity.setEnabled(s != null);
            colour.setEnabled(s != null);
            remove.setEnabled(list.getModel().getSize() > 1);
            if (s != null && ((Number) value.getValue()).doubleValue() != s.value()) {
                value.setValue(s.value());
            }
            if (s != null && ((Number) opacity.getValue()).doubleValue() != s.opacity()) {
                opacity.setValue(s.opacity());
            }
        } finally {
            updating = was;
        }
    }

    private void edit(java.util.function.UnaryOperator<Isosurface> change) {
        int i = list.getSelectedIndex();
        if (updating || i < 0) {
            return;
        }
        List<Isosurface> l = new ArrayList<>(effective(state.settings()));
        l.set(i, change.apply(l.get(i)));
        state.setSettings(state.settings().toBuilder().isosurfaces(l).build());
    }

    private void addSurface() {
        List<Isosurface> l = new ArrayList<>(effective(state.settings()));
        Isosurface from = list.getSelectedValue();
        double top = state.dataset() != null ? state.dataset().volume().max() : 1;
        double v = from != null ? 0.5 * (from.value() + top) : top;
        l.add(new Isosurface(v, 1, 0.85, 0.6, 0.5));
        state.setSettings(state.settings().toBuilder().isosurfaces(l).build());
        list.setSelectedIndex(l.size() - 1);
    }

    private void removeSurface() {
        List<Isosurface> l = new ArrayList<>(effective(state.settings()));
        int i = list.getSelectedIndex();
        if (l.size() > 1 && i >= 0) {
            l.remove(i);
            state.setSettings(state.settings().toBuilder().isosurfaces(l).build());
        }
    }

    /** A small filled square of one colour, for the list's rows. */
    private record Swatch(Color colour) implements javax.swing.Icon {
        @Override
        public void paintIcon(java.awt.Component c, java.awt.Graphics g, int x, int y) {
            g.setColor(colour);
            g.fillRect(x, y, 12, 12);
            g.setColor(Color.GRAY);
            g.drawRect(x, y, 11, 11);
        }

        @Override
        public int getIconWidth() {
            return 12;
        }

        @Override
        public int getIconHeight() {
            return 12;
        }
    }
}
