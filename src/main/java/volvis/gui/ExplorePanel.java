package volvis.gui;

import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.util.List;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;
import javax.swing.JSpinner;
import javax.swing.JToggleButton;
import javax.swing.SpinnerNumberModel;
import volvis.io.FieldInfo;

/**
 * The Explore tab: which field and time step the selected pane shows, playing the steps, the
 * histograms' scope, and the comparison of two to four panes with what they share.
 */
final class ExplorePanel extends JPanel {
    /** What the panel asks of the window. */
    interface Explorer {
        void showField(String field);

        void showStep(int step);

        void setPlaying(boolean on);

        void setHistogramOverSteps(boolean on);

        void setLayout(int panes);

        void setLinkCameras(boolean on);

        void setLinkTime(TimeLink link);

        void setLinkTransferFunctions(boolean on);
    }

    /** How the time steps of the panes follow the selected one. */
    enum TimeLink {
        OFF("independent"), INDEX("by step"), TIME("by time value");

        private final String text;

        TimeLink(String text) {
            this.text = text;
        }

        @Override
        public String toString() {
            return text;
        }
    }

    final JComboBox<String> field = new JComboBox<>();
    final JSlider time = new JSlider(0, 0, 0);
    final JLabel timeLabel = new JLabel(" ");
    final JButton previous = new JButton("◀");
    final JButton next = new JButton("▶");
    final JToggleButton play = new JToggleButton("Play");
    final JSpinner speed = new JSpinner(new SpinnerNumberModel(4.0, 0.25, 60.0, 0.5));
    final JCheckBox loop = new JCheckBox("Loop", true);
    final JComboBox<String> scope = new JComboBox<>(new String[] {"this step", "all steps"});
    final JComboBox<String> layout = new JComboBox<>(new String[] {"single view", "1 x 2", "2 x 2"});
    final JCheckBox linkCameras = new JCheckBox("Link cameras", true);
    final JComboBox<TimeLink> linkTime = new JComboBox<>(TimeLink.values());
    final JCheckBox linkTransferFunctions = new JCheckBox("Link transfer functions of the same field");
    private boolean updating;

    @Override
    public java.awt.Dimension getPreferredSize() {
        // as narrow as the side panel: the combo boxes and the slider stretch, they need not widen it
        java.awt.Dimension d = super.getPreferredSize();
        return new java.awt.Dimension(Math.min(d.width, 360), d.height);
    }

    ExplorePanel(ViewerState state, Explorer explorer) {
        super(new GridBagLayout());
        setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        field.setName("explore-field");
        time.setName("explore-time");
        timeLabel.setName("explore-time-label");
        previous.setName("explore-previous");
        next.setName("explore-next");
        play.setName("explore-play");
        speed.setName("explore-speed");
        loop.setName("explore-loop");
        scope.setName("explore-scope");
        layout.setName("compare-layout");
        linkCameras.setName("compare-link-cameras");
        linkTime.setName("compare-link-time");
        linkTransferFunctions.setName("compare-link-tf");
        previous.setToolTipText("Previous step (Page Up)");
        next.setToolTipText("Next step (Page Down)");
        play.setToolTipText("Play the steps (Space in the view)");

        GridBagConstraints c = new GridBagConstraints();
        c.insets = new Insets(3, 2, 3, 2);
        c.anchor = GridBagConstraints.WEST;
        c.fill = GridBagConstraints.HORIZONTAL;
        c.gridy = 0;
        add(new JLabel("Field"), at(c, 0, 1));
        add(field, at(c, 1, 3));
        c.gridy++;
        add(new JLabel("Time step"), at(c, 0, 1));
        add(time, at(c, 1, 3));
        c.gridy++;
        add(timeLabel, at(c, 1, 3));
        c.gridy++;
        JPanel buttons = new JPanel(new java.awt.FlowLayout(java.awt.FlowLayout.LEFT, 4, 0));
        buttons.add(previous);
        buttons.add(play);
        buttons.add(next);
        buttons.add(new JLabel("steps/s"));
        buttons.add(speed);
        buttons.add(loop);
        add(buttons, at(c, 0, 4));
        c.gridy++;
        add(new JLabel("Histograms over"), at(c, 0, 1));
        add(scope, at(c, 1, 3));
        c.gridy++;
        JLabel compare = new JLabel("Compare");
        compare.setBorder(BorderFactory.createEmptyBorder(12, 0, 0, 0));
        add(compare, at(c, 0, 4));
        c.gridy++;
        add(new JLabel("Panes"), at(c, 0, 1));
        add(layout, at(c, 1, 3));
        c.gridy++;
        add(linkCameras, at(c, 0, 4));
        c.gridy++;
        add(new JLabel("Time steps"), at(c, 0, 1));
        add(linkTime, at(c, 1, 3));
        c.gridy++;
        add(linkTransferFunctions, at(c, 0, 4));
        c.gridy++;
        JLabel hint = new JLabel("<html><body style='width: 260px'>Click a pane to select it: the tabs edit the selected pane, "
                + "and File &gt; Open opens into it.</body></html>");
        add(hint, at(c, 0, 4));
        c.gridy++;
        c.weighty = 1;
        add(new JPanel(), at(c, 0, 4));

        field.addActionListener(e -> {
            if (!updating && field.getSelectedItem() != null) {
                explorer.showField((String) field.getSelectedItem());
            }
        });
        time.addChangeListener(e -> {
            if (!updating) {
                explorer.showStep(time.getValue());
            }
        });
        previous.addActionListener(e -> step(-1));
        next.addActionListener(e -> step(1));
        play.addActionListener(e -> {
            play.setText(play.isSelected() ? "Pause" : "Play");
            explorer.setPlaying(play.isSelected());
        });
        scope.addActionListener(e -> {
            if (!updating) {
                explorer.setHistogramOverSteps(scope.getSelectedIndex() == 1);
            }
        });
        layout.addActionListener(e -> {
            if (!updating) {
                explorer.setLayout(new int[] {1, 2, 4}[layout.getSelectedIndex()]);
            }
        });
        linkCameras.addActionListener(e -> explorer.setLinkCameras(linkCameras.isSelected()));
        linkTime.addActionListener(e -> explorer.setLinkTime((TimeLink) linkTime.getSelectedItem()));
        linkTransferFunctions.addActionListener(e -> explorer.setLinkTransferFunctions(linkTransferFunctions.isSelected()));
        state.addListener(ch -> {
            if (ch == ViewerState.Change.DATASET) {
                show(state.dataset());
            }
        });
        if (state.dataset() != null) {
            show(state.dataset());
        }
    }

    private static GridBagConstraints at(GridBagConstraints c, int x, int width) {
        c.gridx = x;
        c.gridwidth = width;
        c.weightx = x == 0 ? 0 : 1;
        return c;
    }

    private void step(int by) {
        int s = time.getValue() + by;
        if (s >= time.getMinimum() && s <= time.getMaximum()) {
            time.setValue(s);
        }
    }

    /** Stops the Play button without asking the window (it stopped at the last step). */
    void showStopped() {
        play.setSelected(false);
        play.setText("Play");
    }

    /** Shows the selected pane's number of panes in the layout box, without acting on it. */
    void showLayout(int panes) {
        updating = true;
        layout.setSelectedIndex(panes == 1 ? 0 : panes == 2 ? 1 : 2);
        updating = false;
    }

    void show(Dataset d) {
        updating = true;
        try {
            field.removeAllItems();
            if (d.source() != null) {
                List<FieldInfo> fs = d.source().fields();
                for (FieldInfo f : fs) {
                    field.addItem(f.name());
                }
                field.setSelectedItem(d.field());
                int steps = d.source().steps();
                time.setMaximum(Math.max(0, steps - 1));
                time.setValue(d.step());
                time.setMajorTickSpacing(Math.max(1, steps / 10));
                time.setPaintTicks(steps > 1);
                timeLabel.setText("step " + d.step() + " of " + steps + ",  t = " + LoadPanel.num(d.time()));
            } else {
                field.addItem(d.field());
                time.setMaximum(0);
                time.setValue(0);
                timeLabel.setText("one step");
            }
            boolean series = d.source() != null && d.source().steps() > 1;
            time.setEnabled(series);
            previous.setEnabled(series);
            next.setEnabled(series);
            play.setEnabled(series);
            scope.setEnabled(series);
            field.setEnabled(d.source() != null && d.source().fields().size() > 1);
            scope.setSelectedIndex(d.histogram() != d.volume().histogram() ? 1 : 0);
        } finally {
            updating = false;
        }
    }
}
