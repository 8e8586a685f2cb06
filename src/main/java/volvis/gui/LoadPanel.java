package volvis.gui;

import java.awt.BorderLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import javax.swing.BorderFactory;
import javax.swing.DefaultListModel;
import javax.swing.JButton;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JScrollPane;
import javax.swing.ListSelectionModel;
import volvis.volume.Volume;

/** Opening files (button, recent files), the progress of a load, and what the dataset is. */
final class LoadPanel extends JPanel {
    private final JLabel name = new JLabel();
    private final JLabel format = new JLabel();
    private final JLabel fields = new JLabel();
    private final JLabel steps = new JLabel();
    private final JLabel dims = new JLabel();
    private final JLabel spacing = new JLabel();
    private final JLabel origin = new JLabel();
    private final JLabel type = new JLabel();
    private final JLabel range = new JLabel();
    private final JLabel memory = new JLabel();
    final JProgressBar progress = new JProgressBar(0, 1000);
    final JButton cancel = new JButton("Cancel");
    private final DefaultListModel<Path> recentModel = new DefaultListModel<>();
    private final JList<Path> recent = new JList<>(recentModel);

    LoadPanel(ViewerState state, Runnable openDialog, java.util.function.Consumer<Path> open) {
        super(new BorderLayout());
        setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        JPanel top = new JPanel(new GridBagLayout());
        GridBagConstraints c = new GridBagConstraints();
        c.gridx = 0;
        c.gridy = 0;
        c.anchor = GridBagConstraints.WEST;
        c.fill = GridBagConstraints.HORIZONTAL;
        c.insets = new Insets(2, 2, 2, 2);
        c.gridwidth = 2;
        JButton openButton = new JButton("Open volume...");
        openButton.setName("open");
        openButton.addActionListener(e -> openDialog.run());
        top.add(openButton, c);
        c.gridy++;
        JPanel bar = new JPanel(new BorderLayout(4, 0));
        progress.setStringPainted(true);
        progress.setString("");
        progress.setName("progress");
        cancel.setEnabled(false);
        cancel.setName("cancel-load");
        bar.add(progress, BorderLayout.CENTER);
        bar.add(cancel, BorderLayout.EAST);
        top.add(bar, c);
        c.gridwidth = 1;
        row(top, c, "Dataset", name);
        row(top, c, "Format", format);
        row(top, c, "Fields", fields);
        row(top, c, "Time steps", steps);
        row(top, c, "Dimensions", dims);
        row(top, c, "Spacing", spacing);
        row(top, c, "Origin", origin);
        row(top, c, "Type", type);
        row(top, c, "Value range", range);
        row(top, c, "Memory", memory);
        name.setName("dataset-name");
        dims.setName("dataset-dims");
        format.setName("dataset-format");
        fields.setName("dataset-fields");
        steps.setName("dataset-steps");
        add(top, BorderLayout.NORTH);
        JPanel rec = new JPanel(new BorderLayout());
        rec.setBorder(BorderFactory.createTitledBorder("Recent files (double click to open)"));
        recent.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        recent.addMouseListener(new java.awt.event.MouseAdapter() {
            @Override
            public void mouseClicked(java.awt.event.MouseEvent e) {
                // on an entry: JList selects the nearest row for a click below the last one
                int i = recent.locationToIndex(e.getPoint());
                java.awt.Rectangle cell = i >= 0 ? recent.getCellBounds(i, i) : null;
                if (e.getClickCount() == 2 && cell != null && cell.contains(e.getPoint())) {
                    open.accept(recent.getModel().getElementAt(i));
                }
            }
        });
        // Enter opens the selected entry, as a double click does
        recent.getInputMap(javax.swing.JComponent.WHEN_FOCUSED).put(javax.swing.KeyStroke.getKeyStroke(java.awt.event.KeyEvent.VK_ENTER, 0), "open-recent");
        recent.getActionMap().put("open-recent", new javax.swing.AbstractAction() {
            @Override
            public void actionPerformed(java.awt.event.ActionEvent e) {
                if (recent.getSelectedValue() != null) {
                    open.accept(recent.getSelectedValue());
                }
            }
        });
        rec.add(new JScrollPane(recent), BorderLayout.CENTER);
        add(rec, BorderLayout.CENTER);
        JLabel hint = new JLabel("<html>Reads VTK image data (.vti), ParaView collections (.pvd) and folders of numbered files, NRRD, MetaImage, NIfTI and AVS fields (.fld). Drop a file or folder onto the window to open it.</html>");
        hint.setBorder(BorderFactory.createEmptyBorder(6, 2, 0, 2));
        add(hint, BorderLayout.SOUTH);
        state.addListener(ch -> {
            if (ch == ViewerState.Change.DATASET || ch == ViewerState.Change.GRADIENT) {
                show(state.dataset());
            }
        });
    }

    /** A number as a person writes it: no trailing zeros, at most six significant digits. */
    static String num(double d) {
        if (d == Math.rint(d) && Math.abs(d) < 1e9) {
            return Long.toString((long) d);
        }
        return new java.math.BigDecimal(String.format(Locale.ROOT, "%.6g", d)).stripTrailingZeros().toPlainString();
    }

    private static void row(JPanel p, GridBagConstraints c, String label, JLabel value) {
        c.gridy++;
        c.gridx = 0;
        c.weightx = 0;
        p.add(new JLabel(label + ":"), c);
        c.gridx = 1;
        c.weightx = 1;
        p.add(value, c);
        c.gridx = 0;
    }

    /** Shows a load under way: {@code what}, {@code fraction} done, Cancel enabled. */
    void showProgress(String what, double fraction) {
        showBar(what, fraction, true);
    }

    /** Work after a load (the gradient) at {@code fraction}: shown like a load's progress, but it has no Cancel. */
    void showBackground(String what, double fraction) {
        showBar(what, fraction, false);
    }

    private void showBar(String what, double fraction, boolean cancellable) {
        progress.setString(what);
        progress.setValue((int) Math.round(1000 * Math.max(0, Math.min(1, fraction))));
        cancel.setEnabled(cancellable);
    }

    /** No load under way. */
    void showIdle() {
        progress.setValue(0);
        progress.setString("");
        cancel.setEnabled(false);
    }

    /** What Cancel does. */
    void onCancel(Runnable r) {
        for (var l : cancel.getActionListeners()) {
            cancel.removeActionListener(l);
        }
        cancel.addActionListener(e -> r.run());
    }

    void setRecent(List<Path> files) {
        recentModel.clear();
        files.forEach(recentModel::addElement);
    }

    private void show(Dataset d) {
        Volume v = d.volume();
        double[] s = v.spacing();
        double[] o = v.origin();
        name.setText(d.title());
        name.setToolTipText(d.file() != null ? d.file().toString() : null);
        format.setText(d.formatName());
        if (d.source() != null) {
            List<String> names = d.source().fields().stream().map(volvis.io.FieldInfo::name).toList();
            fields.setText(names.size() == 1 ? names.get(0) : d.field() + " (of " + names.size() + ": " + String.join(", ", names) + ")");
            fields.setToolTipText(String.join(", ", names));
            double[] t = d.source().times();
            steps.setText(t.length == 1 ? "1" : t.length + " (step " + d.step() + ", time " + num(t[d.step()]) + ")");
        } else {
            fields.setText(v.name());
            steps.setText("1");
        }
        dims.setText(v.nx() + " x " + v.ny() + " x " + v.nz());
        spacing.setText(num(s[0]) + "  " + num(s[1]) + "  " + num(s[2]));
        origin.setText(num(o[0]) + "  " + num(o[1]) + "  " + num(o[2]));
        type.setText(v.type().label());
        range.setText(rangeText(v));
        long values = v.voxelCount() * 4;
        long gradient = v.voxelCount() * (d.gradient() != null ? d.gradient().bytesPerVoxel()
                : volvis.volume.GradientVolume.bytesPerVoxel(v.voxelCount()));
        if (d.gradient() != null) {
            memory.setText(volvis.volume.MemoryBudget.formatBytes(values + gradient) + " (volume + gradient)");
            memory.setToolTipText(volvis.volume.MemoryBudget.formatBytes(values) + " for the volume's values and "
                    + volvis.volume.MemoryBudget.formatBytes(gradient) + " for its gradient");
        } else {
            // computed when shading or the 2D transfer function first needs it; the short form fits the panel's width, the
            // tooltip says it whole
            memory.setText(volvis.volume.MemoryBudget.formatBytes(values) + " (+ " + volvis.volume.MemoryBudget.formatBytes(gradient)
                    + " gradient)");
            memory.setToolTipText(volvis.volume.MemoryBudget.formatBytes(values) + " for the volume's values; the gradient, computed "
                    + "when shading or the 2D transfer function first needs it, would add " + volvis.volume.MemoryBudget.formatBytes(gradient));
        }
    }

    /** "0 .. 255", with "(12 NaN or infinite)" when some values were, or "no finite values" when all were. */
    static String rangeText(volvis.volume.Volume v) {
        long bad = v.nonFiniteCount();
        if (bad == v.voxelCount()) {
            return "no finite values";
        }
        return num(v.min()) + " .. " + num(v.max()) + (bad > 0 ? "  (" + bad + " NaN or infinite)" : "");
    }

    /** The recent files' list (for tests). */
    JList<Path> recentList() {
        return recent;
    }
}
