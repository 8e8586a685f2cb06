package volvis.gui;

import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import javax.swing.BorderFactory;
import javax.swing.ButtonGroup;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JRadioButton;
import javax.swing.JSlider;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import volvis.render.ColourMap;
import volvis.render.Interpolation;
import volvis.render.Phong;
import volvis.render.RenderMode;
import volvis.render.RenderSettings;

/**
 * Mode, shading and sampling controls; every change goes straight into the {@link ViewerState}. In its tab's
 * scroll pane it takes the pane's width whenever that holds its controls at their least (the fields then
 * narrow or widen with the panel), and scrolls sideways only below that.
 */
final class RaycasterPanel extends JPanel implements javax.swing.Scrollable {
    private final ViewerState state;
    private final java.util.Map<RenderMode, JRadioButton> modes = new java.util.EnumMap<>(RenderMode.class);
    private final JCheckBox shading = new JCheckBox("Phong shading");
    private final JSpinner ambient = spinner(Phong.DEFAULT.ambient(), 0, 1, 0.05);
    private final JSpinner diffuse = spinner(Phong.DEFAULT.diffuse(), 0, 1, 0.05);
    private final JSpinner specular = spinner(Phong.DEFAULT.specular(), 0, 1, 0.05);
    private final JSpinner shininess = spinner(Phong.DEFAULT.shininess(), 1, 200, 1);
    private final JSpinner budget = new JSpinner(new SpinnerNumberModel(FrameBudget.DEFAULT_MILLIS, 5, 1000, 1));
    private final JSpinner step = spinner(0.5, 0.05, 10, 0.05);
    private final JSpinner interactiveStep = spinner(1, 1, 8, 0.5);
    private final JCheckBox autoStep = new JCheckBox("automatic", true);
    /** The filters in the order the combo lists them: trilinear (the default) first. */
    private static final Interpolation[] FILTERS = {Interpolation.TRILINEAR, Interpolation.NEAREST,
            Interpolation.CUBIC_BSPLINE, Interpolation.CATMULL_ROM};
    private final JComboBox<String> interpolation = new JComboBox<>(java.util.Arrays.stream(FILTERS)
            .map(Interpolation::displayName).toArray(String[]::new));
    private final JCheckBox jitter = new JCheckBox("Jitter ray starts (removes wood-grain rings)");
    private final JSlider termination = new JSlider(50, 100, 99);
    /** The colour map of the modes that map one value per ray, enabled with such a mode. */
    final JComboBox<ColourMap> colourMap = new JComboBox<>(ColourMap.values());
    final JCheckBox legend = new JCheckBox("Colour legend");
    /** The values at the colour map's ends, and whether they come from the data (the slicer's values of interest). */
    final NumberSpinner windowLo = new NumberSpinner("window-lo", 6, 1);
    final NumberSpinner windowHi = new NumberSpinner("window-hi", 6, 1);
    final JCheckBox autoWindow = new JCheckBox("Window from the data");
    final JComboBox<volvis.render.Slice.Axis> sliceAxis = new JComboBox<>(volvis.render.Slice.Axis.values());
    final JSlider slicePosition = new JSlider(0, 1000, 500);
    final JLabel sliceWhere = new JLabel(" ");
    /** The isosurface mode's surfaces. */
    final IsosurfacePanel isosurfaces;
    /** The crop box and the clipping plane. */
    final CropPanel cropping;
    private boolean updating;

    /** Hears the slicer's plane chosen by the user (x, y or z), so that the view can face it. */
    private java.util.function.Consumer<volvis.render.Slice.Axis> planeListener = a -> { };

    void setPlaneListener(java.util.function.Consumer<volvis.render.Slice.Axis> l) {
        planeListener = l;
    }

    RaycasterPanel(ViewerState state) {
        super(new GridBagLayout());
        this.state = state;
        setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        GridBagConstraints c = new GridBagConstraints();
        c.gridx = 0;
        c.gridy = 0;
        c.anchor = GridBagConstraints.WEST;
        c.fill = GridBagConstraints.HORIZONTAL;
        c.insets = new Insets(2, 2, 2, 2);
        c.gridwidth = 2;
        add(section("Mode"), c);
        ButtonGroup group = new ButtonGroup();
        for (RenderMode m : RenderMode.values()) {
            JRadioButton b = new JRadioButton(m.displayName() + (m.key() <= 9 ? "   (" + m.key() + ")" : ""));
            b.setName("mode-" + m.label());
            b.addActionListener(e -> apply());
            group.add(b);
            modes.put(m, b);
            c.gridy++;
            add(b, c);
        }
        c.gridwidth = 1;
        colourMap.setName("colour-map");
        colourMap.setToolTipText("Colours of the modes that show one value per ray, over the window below");
        colourMap.setRenderer(new javax.swing.DefaultListCellRenderer() {
            @Override
            public java.awt.Component getListCellRendererComponent(javax.swing.JList<?> list, Object value, int index, boolean sel, boolean focus) {
                return super.getListCellRendererComponent(list, value instanceof ColourMap m ? m.displayName() : value, index, sel, focus);
            }
        });
        row(c, "Colour map", colourMap);
        legend.setName("legend");
        legend.setToolTipText("A bar of the colour map with the range and the field, in the view and in saved images");
        underField(c, legend);
        JPanel ends = new JPanel(new java.awt.GridLayout(1, 2, 4, 0));
        ends.add(windowLo);
        ends.add(windowHi);
        windowLo.setToolTipText("The value shown as the colour map's bottom (black in grey), and every value below it");
        windowHi.setToolTipText("The value shown as the colour map's top, and every value above it");
        row(c, "Window (low, high)", ends);
        autoWindow.setName("window-automatic");
        autoWindow.setToolTipText("The slicer: the values of interest (2nd to 99.5th percentile outside the background); the other modes: the whole range");
        underField(c, autoWindow);
        c.gridwidth = 2;
        c.gridy++;
        add(section("Slice"), c);
        c.gridwidth = 1;
        sliceAxis.setName("slice-axis");
        sliceAxis.setRenderer(new javax.swing.DefaultListCellRenderer() {
            @Override
            public java.awt.Component getListCellRendererComponent(javax.swing.JList<?> list, Object value, int index, boolean sel, boolean focus) {
                return super.getListCellRendererComponent(list, value instanceof volvis.render.Slice.Axis a ? a.label() : value, index, sel, focus);
            }
        });
        slicePosition.setName("slice-position");
        sliceWhere.setName("slice-where");
        slicePosition.setToolTipText("The slice's position through the volume ([ and ] in the view move it a voxel, the view-aligned plane a hundredth of the way)");
        row(c, "Plane", sliceAxis);
        row(c, "Position", slicePosition);
        row(c, "", sliceWhere);
        c.gridwidth = 2;
        c.gridy++;
        add(section("Isosurfaces"), c);
        c.gridy++;
        isosurfaces = new IsosurfacePanel(state);
        add(isosurfaces, c);
        c.gridy++;
        add(section("Crop box and clipping plane"), c);
        c.gridy++;
        cropping = new CropPanel(state);
        add(cropping, c);
        c.gridy++;
        add(section("Shading"), c);
        c.gridy++;
        shading.setName("shading");
        add(shading, c);
        c.gridwidth = 1;
        row(c, "Ambient", ambient);
        row(c, "Diffuse", diffuse);
        row(c, "Specular", specular);
        row(c, "Shininess", shininess);
        c.gridwidth = 2;
        c.gridy++;
        add(section("Sampling"), c);
        c.gridwidth = 1;
        budget.setName("frame-budget");
        row(c, "Drag frame time (ms)", budget);
        budget.setToolTipText("While you drag, each frame traces every k-th pixel in x and y (and interpolates the rest), "
                + "k chosen so that the frame takes at most this long; when you let go it refines to full quality");
        row(c, "Step while dragging (x)", interactiveStep);
        interactiveStep.setToolTipText("While you drag, multiply the sample step by this as well (1 keeps full depth quality)");
        row(c, "Step (world units)", step);
        autoStep.setToolTipText("Half the smallest spacing, or the least step that renders where the spacings differ by thousands of times");
        underField(c, autoStep);
        interpolation.setName("interpolation");
        row(c, "Interpolation", interpolation);
        termination.setMajorTickSpacing(10);
        termination.setPaintTicks(true);
        row(c, "Early termination (%)", termination);
        c.gridwidth = 2;
        c.gridy++;
        add(jitter, c);
        c.gridy++;
        c.weighty = 1;
        add(new JPanel(), c);
        step.setName("step");
        autoStep.setName("step-automatic");
        for (JSpinner s : new JSpinner[] {ambient, diffuse, specular, shininess, budget, step, interactiveStep}) {
            s.addChangeListener(e -> apply());
            refuseVisibly(s);
        }
        shading.addActionListener(e -> apply());
        autoStep.addActionListener(e -> apply());
        interpolation.addActionListener(e -> apply());
        jitter.addActionListener(e -> apply());
        colourMap.addActionListener(e -> {
            // a newly chosen map brings its own default for the legend (on for the maps whose colours say nothing alone)
            ColourMap m = (ColourMap) colourMap.getSelectedItem();
            if (!updating && m != null && m != state.settings().colourMap()) {
                legend.setSelected(m.legendByDefault());
            }
            apply();
        });
        legend.addActionListener(e -> apply());
        autoWindow.addActionListener(e -> {
            apply();
            // the window in force shown again: from the data, where a refused end may still show
            windowLo.clearMark();
            windowHi.clearMark();
            showWindow(state.settings());
        });
        for (NumberSpinner w : new NumberSpinner[] {windowLo, windowHi}) {
            w.addChangeListener(e -> {
                if (updating) {
                    return;
                }
                // a value typed or stepped makes the window the user's own
                windowEdited = w;
                autoWindow.setSelected(false);
                apply();
                windowEdited = null;
                // refused: the box says the window in force, which stayed
                autoWindow.setSelected(state.settings().window().automatic());
            });
        }
        sliceAxis.addActionListener(e -> apply());
        slicePosition.addChangeListener(e -> {
            followAdjusting(slicePosition, 0);
            apply();
        });
        termination.addChangeListener(e -> {
            followAdjusting(termination, 1);
            apply();
        });
        state.addListener(ch -> {
            if (ch == ViewerState.Change.SETTINGS || ch == ViewerState.Change.DATASET) {
                show(state.settings());
            }
        });
        show(state.settings());
    }

    @Override
    public java.awt.Dimension getPreferredScrollableViewportSize() {
        return getPreferredSize();
    }

    @Override
    public int getScrollableUnitIncrement(java.awt.Rectangle visible, int orientation, int direction) {
        return 16;
    }

    @Override
    public int getScrollableBlockIncrement(java.awt.Rectangle visible, int orientation, int direction) {
        return Math.max(16, (orientation == javax.swing.SwingConstants.VERTICAL ? visible.height : visible.width) - 16);
    }

    @Override
    public boolean getScrollableTracksViewportWidth() {
        return getParent() instanceof javax.swing.JViewport v && v.getWidth() >= getMinimumSize().width;
    }

    @Override
    public boolean getScrollableTracksViewportHeight() {
        return false;
    }

    private static JLabel section(String text) {
        JLabel l = new JLabel(text);
        l.setFont(l.getFont().deriveFont(java.awt.Font.BOLD));
        l.setBorder(BorderFactory.createEmptyBorder(8, 0, 2, 0));
        return l;
    }

    /** {@code box} on the next row, under the fields' column (a choice that belongs to the field above). */
    private void underField(GridBagConstraints c, JComponent box) {
        c.gridy++;
        c.gridx = 1;
        add(box, c);
        c.gridx = 0;
    }

    private void row(GridBagConstraints c, String label, JComponent field) {
        c.gridy++;
        c.gridx = 0;
        c.weightx = 0;
        add(new JLabel(label), c);
        c.gridx = 1;
        c.weightx = 1;
        add(field, c);
        c.gridx = 0;
        c.weightx = 0;
    }

    /**
     * The step control in the shown volume's units: from a twentieth of its smallest spacing to ten spacings, in
     * twentieths, but no finer than the least step that renders the volume ({@link volvis.render.RaycastRenderer#leastStep}),
     * holding {@code chosen} (or, with the automatic step, the step the renderer takes, half the smallest spacing or
     * that least, where unticking the box starts). A fixed range in world units fits millimetre data and no other: kilometre cells asked for
     * thousands of samples a voxel, micrometre ones could not be sampled finer than fifty voxels.
     */
    private double fitStep(double chosen) {
        Dataset d = state.dataset();
        if (d == null) {
            return chosen;
        }
        double[] sp = d.volume().spacing();
        double voxel = Math.min(Math.abs(sp[0]), Math.min(Math.abs(sp[1]), Math.abs(sp[2])));
        if (!(voxel > 0) || Double.isInfinite(voxel)) {
            voxel = 1;
        }
        // no finer than renders: spacings that differ by thousands of times would take too many samples along the longest
        double least = volvis.render.RaycastRenderer.leastStep(d.volume());
        double lo = Math.max(voxel / 20, least);
        double hi = Math.max(voxel * 10, 20 * lo);
        double auto = volvis.render.RaycastRenderer.defaultStep(d.volume());
        double value = chosen > 0 ? Math.max(lo, Math.min(hi, chosen)) : Math.max(lo, Math.min(hi, auto));
        SpinnerNumberModel m = (SpinnerNumberModel) step.getModel();
        if (((Number) m.getMinimum()).doubleValue() != lo || ((Number) m.getMaximum()).doubleValue() != hi) {
            step.setModel(new SpinnerNumberModel(value, lo, hi, lo));
            // decimals down to the smallest step, and no more
            int decimals = Math.max(0, 1 - (int) Math.floor(Math.log10(lo)));
            step.setEditor(new JSpinner.NumberEditor(step, decimals == 0 ? "0" : "0." + "#".repeat(decimals)));
        } else {
            step.setValue(value);
        }
        return chosen > 0 ? value : chosen;
    }

    /** The step {@link #show} fitted into the shown volume's range (the settings' own, or 0 for the automatic step). */
    private double refit;

    /**
     * A number typed into {@code s} that it refuses (outside its range, or no number) is said when Enter is pressed: a red
     * outline and a tooltip naming the range, and the field shows the value in force again, instead of keeping the
     * refused text until it loses the focus. The next accepted value clears the mark.
     */
    private static void refuseVisibly(JSpinner s) {
        watch(s);
        // the step's model and editor are replaced when its range is refitted to a volume
        s.addPropertyChangeListener("editor", e -> watch(s));
        s.addChangeListener(e -> unmark(s));
    }

    private static void watch(JSpinner s) {
        javax.swing.JFormattedTextField f = ((JSpinner.DefaultEditor) s.getEditor()).getTextField();
        f.addKeyListener(new java.awt.event.KeyAdapter() {
            @Override
            public void keyPressed(java.awt.event.KeyEvent e) {
                if (e.getKeyCode() != java.awt.event.KeyEvent.VK_ENTER || f.isEditValid()) {
                    return;
                }
                String typed = f.getText();
                SpinnerNumberModel m = (SpinnerNumberModel) s.getModel();
                if (s.getClientProperty("volvis.help") == null) {
                    s.putClientProperty("volvis.help", s.getToolTipText() == null ? "" : s.getToolTipText());
                }
                s.putClientProperty("JComponent.outline", "error");
                String why = "Refused: " + typed.trim() + " (it must lie in " + NumberSpinner.format(((Number) m.getMinimum()).doubleValue())
                        + " .. " + NumberSpinner.format(((Number) m.getMaximum()).doubleValue()) + ")";
                s.setToolTipText(why);
                f.setToolTipText(why);
                f.setValue(f.getValue());
            }
        });
    }

    private static void unmark(JSpinner s) {
        Object help = s.getClientProperty("volvis.help");
        if (help == null) {
            return;
        }
        s.putClientProperty("JComponent.outline", null);
        s.setToolTipText(help.toString().isEmpty() ? null : help.toString());
        ((JSpinner.DefaultEditor) s.getEditor()).getTextField().setToolTipText(null);
        s.putClientProperty("volvis.help", null);
    }

    /** Why the value last typed into {@code s} was refused, or null (tests). */
    static String refusal(JSpinner s) {
        return s.getClientProperty("volvis.help") != null ? s.getToolTipText() : null;
    }

    private static JSpinner spinner(double value, double min, double max, double stepSize) {
        return new JSpinner(new SpinnerNumberModel(value, min, max, stepSize));
    }

    private static double value(JSpinner s) {
        return ((Number) s.getValue()).doubleValue();
    }

    private void show(RenderSettings s) {
        updating = true;
        try {
            modes.get(s.mode()).setSelected(true);
            shading.setSelected(s.shading());
            ambient.setValue(s.phong().ambient());
            diffuse.setValue(s.phong().diffuse());
            specular.setValue(s.phong().specular());
            shininess.setValue(s.phong().shininess());
            budget.setValue(state.frameBudgetMillis());
            interactiveStep.setValue(s.interactiveStepFactor());
            autoStep.setSelected(s.step() == 0);
            step.setEnabled(s.step() != 0);
            refit = fitStep(s.step());
            interpolation.setSelectedIndex(java.util.Arrays.asList(FILTERS).indexOf(s.interpolation()));
            jitter.setSelected(s.jitter() > 0);
            termination.setValue((int) Math.round(100 * s.earlyTermination()));
            colourMap.setSelectedItem(s.colourMap());
            legend.setSelected(s.legend());
            colourMap.setEnabled(s.mode().usesColourMap());
            legend.setEnabled(s.mode().usesColourMap());
            showWindow(s);
            sliceAxis.setSelectedItem(s.slice().axis());
            slicePosition.setValue((int) Math.round(1000 * s.slice().position()));
            sliceWhere.setText(where(s.slice()));
        } finally {
            updating = false;
        }
        if (refit != s.step()) {
            // a step of the user's own outside this volume's range (set on another file's grid): the one shown is the one used
            state.setSettings(s.toBuilder().step(refit).build());
        }
    }

    /**
     * The window in force: the settings' own, or the one chosen from the data (shown, so that it can be edited from there);
     * editable with a colour-mapped mode that colours through a map.
     */
    private void showWindow(RenderSettings s) {
        Dataset d = state.dataset();
        boolean mapped = s.mode().usesColourMap() && s.colourMap() != ColourMap.TRANSFER_FUNCTION;
        autoWindow.setSelected(s.window().automatic());
        autoWindow.setEnabled(mapped);
        windowLo.setEnabled(mapped);
        windowHi.setEnabled(mapped);
        if (d == null) {
            return;
        }
        float[] w = ColourMap.window(d.volume(), s);
        windowLo.show(w[0]);
        windowHi.show(w[1]);
        // the arrows step a hundredth of the volume's range
        double range = d.volume().max() - d.volume().min();
        windowLo.setStep(range > 0 ? range / 100 : 1);
        windowHi.setStep(range > 0 ? range / 100 : 1);
    }

    /** The end of the window being edited (its change is being applied), or null. */
    private NumberSpinner windowEdited;

    /**
     * The window the controls say: from the data, or the two values when the low one is below the high one and both fit
     * a float; else the window in force, the refusal shown on the end edited.
     */
    private volvis.render.ColourWindow window() {
        if (autoWindow.isSelected()) {
            return volvis.render.ColourWindow.AUTO;
        }
        double lo = windowLo.number();
        double hi = windowHi.number();
        NumberSpinner edited = windowEdited != null ? windowEdited : windowHi;
        NumberSpinner other = edited == windowLo ? windowHi : windowLo;
        try {
            volvis.render.ColourWindow w = new volvis.render.ColourWindow(lo, hi);
            edited.clearError();
            other.clearError();
            return w;
        } catch (IllegalArgumentException e) {
            edited.showError(edited == windowLo ? "Refused: the low end must lie below the high end (" + NumberSpinner.format(hi) + ")"
                    : "Refused: the high end must lie above the low end (" + NumberSpinner.format(lo) + ")");
            return state.settings().window();
        }
    }

    /** Whether each slider (the slice's position, the termination threshold) has marked the state adjusting. */
    private final boolean[] sliderAdjusting = new boolean[2];

    /**
     * Marks the state adjusting while slider {@code which} is dragged, and unmarks it when the drag ends: only the
     * slider's own mark, so that a value set while something else adjusts (steps playing, a drag in the view) does
     * not end that.
     */
    private void followAdjusting(JSlider slider, int which) {
        boolean now = slider.getValueIsAdjusting();
        if (now != sliderAdjusting[which]) {
            sliderAdjusting[which] = now;
            state.setAdjusting(now);
        }
    }

    private void apply() {
        if (updating) {
            return;
        }
        RenderMode mode = state.settings().mode();
        for (RenderMode m : RenderMode.values()) {
            if (modes.get(m).isSelected()) {
                mode = m;
            }
        }
        step.setEnabled(!autoStep.isSelected());
        RenderSettings s = state.settings().toBuilder().mode(mode).shading(shading.isSelected())
                .phong(new Phong(value(ambient), value(diffuse), value(specular), value(shininess)))
                .interactiveStepFactor(value(interactiveStep))
                .step(autoStep.isSelected() ? 0 : value(step))
                .interpolation(FILTERS[interpolation.getSelectedIndex()])
                .jitter(jitter.isSelected() ? 1 : 0)
                .earlyTermination(Math.max(0.5, termination.getValue() / 100.0))
                .colourMap((ColourMap) colourMap.getSelectedItem())
                .window(window())
                .legend(legend.isSelected())
                .slice(new volvis.render.Slice((volvis.render.Slice.Axis) sliceAxis.getSelectedItem(), slicePosition.getValue() / 1000.0)).build();
        sliceWhere.setText(where(s.slice()));
        state.setFrameBudgetMillis(value(budget));
        RenderSettings before = state.settings();
        state.setSettings(s);
        if (turnsToPlane(before, s)) {
            // a grid plane the slicer now shows is turned to face the viewer (an x or y plane is edge on from the default view)
            planeListener.accept(s.slice().axis());
        }
    }

    /**
     * Whether going from {@code before} to {@code after} is the slicer coming to show a plane of the grid (x, y or z): the
     * slicer chosen with one, or another one chosen in the slicer. The same plane chosen again, or a plane in another
     * mode (there it is only outlined), is not.
     */
    static boolean turnsToPlane(RenderSettings before, RenderSettings after) {
        volvis.render.Slice.Axis a = after.slicerGridPlane();
        return a != null && a != before.slicerGridPlane();
    }

    /** "z = 41.5 (voxel 28 of 93)": where the slice lies, in the grid's units and in voxels. */
    private String where(volvis.render.Slice slice) {
        Dataset d = state.dataset();
        if (d == null) {
            return " ";
        }
        int a = slice.axis().index();
        if (a < 0) {
            return String.format(java.util.Locale.ROOT, "%.0f %% from the near side", 100 * slice.position());
        }
        int n = d.volume().dims()[a];
        double voxel = slice.voxel(n);
        double at = d.volume().origin()[a] + voxel * d.volume().spacing()[a];
        return String.format(java.util.Locale.ROOT, "%s = %s (voxel %s of %d)", "xyz".charAt(a), LoadPanel.num(at),
                LoadPanel.num(Math.round(voxel * 10) / 10.0), n);
    }

    /**
     * Moves the slice by {@code voxels} along its axis, onto whole voxels: from a slice between two (a plane chosen
     * after another axis's, which keeps its share of the way), the first step goes to the next voxel that way. The
     * view-aligned slice moves a hundredth of the way a step.
     */
    void nudgeSlice(int voxels) {
        Dataset d = state.dataset();
        volvis.render.Slice s = state.settings().slice();
        if (d == null) {
            return;
        }
        int a = s.axis().index();
        double position;
        if (a < 0) {
            position = s.position() + 0.01 * voxels;
        } else {
            int n = d.volume().dims()[a];
            double voxel = s.voxel(n);
            // a voxel within a millionth counts as whole: positions are shares of the way, not exact in binary
            double from = voxels > 0 ? Math.floor(voxel + 1e-6) : Math.ceil(voxel - 1e-6);
            position = n > 1 ? (from + voxels) / (n - 1) : 0;
        }
        state.setSettings(state.settings().toBuilder().slice(new volvis.render.Slice(s.axis(), Math.max(0, Math.min(1, position)))).build());
    }
}
