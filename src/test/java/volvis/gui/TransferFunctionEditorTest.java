package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Component;
import java.awt.Container;
import java.awt.Dimension;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;
import javax.imageio.ImageIO;
import javax.swing.JComponent;
import javax.swing.SwingUtilities;
import org.assertj.swing.core.BasicRobot;
import org.assertj.swing.core.MouseButton;
import org.assertj.swing.core.Robot;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.fixture.FrameFixture;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.TestData;
import volvis.tf.ControlPoint;
import volvis.tf.DefaultTransferFunctions;
import volvis.tf.TransferFunction;
import volvis.tf.TransferFunction2D;
import volvis.tf.TriangleWidget;

/** The 1D and 2D transfer-function editors as a user meets them. */
class TransferFunctionEditorTest {
    private Robot robot;
    private FrameFixture fixture;
    private MainWindow window;

    @TempDir
    Path tmp;

    @BeforeEach
    void open() {
        GuiTestSupport.requireDisplay();
        robot = BasicRobot.robotWithNewAwtHierarchy();
        window = GuiActionRunner.execute(() -> MainWindow.create(null));
        fixture = new FrameFixture(robot, window);
        fixture.show();
        GuiTestSupport.waitFor("the head phantom", 120, () -> on(() -> window.state.dataset() != null));
        GuiTestSupport.settle(robot, window);
    }

    @AfterEach
    void close() {
        GuiTestSupport.cleanUp(fixture, robot);
    }

    private static <T> T on(Supplier<T> s) {
        return GuiActionRunner.execute(s::get);
    }

    private void selectTab(String title) {
        GuiActionRunner.execute(() -> window.tabs.setSelectedIndex(window.tabs.indexOfTab(title)));
        robot.waitForIdle();
    }

    private TransferFunction tf() {
        return on(() -> window.state.dataset().transferFunction());
    }

    private TransferFunction2D tf2() {
        return on(() -> window.state.dataset().transferFunction2D());
    }

    private List<ControlPoint> points() {
        return on(() -> List.copyOf(window.state.dataset().transferFunction().points()));
    }

    private List<TriangleWidget> widgets() {
        return on(() -> List.copyOf(window.state.dataset().transferFunction2D().widgets()));
    }

    /** Clicks control point {@code i} of the 1D editor. */
    private void clickPoint(int i) {
        TransferFunctionView v = window.tfPanel.view;
        Point at = on(() -> {
            ControlPoint p = tf().point(i);
            return new Point(v.xOf(p.value()), v.yOf(p.color().a()));
        });
        String before = on(() -> describe(v));
        GuiTestSupport.clickAt(robot, v, at);
        GuiTestSupport.waitFor("point " + i + " selected", 10, () -> on(() -> v.selected() == i),
                () -> "clicked at " + at.x + "," + at.y + " with " + before + "; now " + on(() -> describe(v)) + "; " + GuiTestSupport.windows());
    }

    /** The editor's size, selection and points on screen, for a failure's message. */
    private static String describe(TransferFunctionView v) {
        StringBuilder s = new StringBuilder().append(v.getWidth()).append('x').append(v.getHeight())
                .append(", selected ").append(v.selected()).append(", points");
        TransferFunction f = v.transferFunction();
        for (int k = 0; f != null && k < f.size(); k++) {
            s.append(' ').append(v.xOf(f.point(k).value())).append(',').append(v.yOf(f.point(k).color().a()));
        }
        return s.toString();
    }

    private void ctrl(int key, boolean shift) {
        robot.pressKey(KeyEvent.VK_CONTROL);
        if (shift) {
            robot.pressKey(KeyEvent.VK_SHIFT);
        }
        robot.pressAndReleaseKey(key);
        if (shift) {
            robot.releaseKey(KeyEvent.VK_SHIFT);
        }
        robot.releaseKey(KeyEvent.VK_CONTROL);
        robot.waitForIdle();
    }

    private void screenshot(String name) throws Exception {
        robot.waitForIdle();
        Rectangle r = on(() -> window.getBounds());
        BufferedImage img = new java.awt.Robot().createScreenCapture(r);
        ImageIO.write(img, "png", TestData.output("screenshots").resolve(name + ".png").toFile());
    }

    /** Opens a file as File > Open does: with unsaved edits the window asks first, and the test answers Yes. */
    private void loadDataset(String relative) {
        Path file = TestData.dataset(relative);
        boolean asks = on(() -> window.selectedPane().hasUnsavedEdits());
        javax.swing.SwingUtilities.invokeLater(() -> window.load(file));
        if (asks) {
            GuiTestSupport.answer(fixture, java.util.regex.Pattern.compile(".*unsaved edits.*"), true);
        }
        GuiTestSupport.waitFor(relative + " loaded", 120, () -> on(() -> file.equals(window.state.dataset().file())),
                () -> on(window::statusText) + "; " + GuiTestSupport.windows());
    }

    @Test
    void theDataPlacedPresetsAreComputedOffTheEventThreadAndALaterChoiceWins() throws Exception {
        selectTab("Transfer function");
        volvis.volume.Volume v = on(() -> window.state.dataset().volume());
        List<ControlPoint> bone = volvis.tf.CtPresets.create("ct-bone", v, volvis.tf.CtPresets.TOP_OPACITY).points();
        String before = tf().name();
        // the call returns before the preset is shown: its histogram pass runs in the background
        String during = on(() -> {
            window.tfPanel.applyPreset("ct-bone");
            return tf().name() + ", placing " + (window.tfPanel.placing() != null);
        });
        assertEquals(before + ", placing true", during);
        GuiTestSupport.waitFor("ct-bone placed", 30, () -> "ct-bone".equals(tf().name()));
        assertEquals(bone, points());
        assertFalse(on(() -> window.tfPanel.hasUnsavedEdits()), "a preset counts as loaded");

        // a preset chosen while another is still being placed wins: the first is dropped, not applied over it
        javax.swing.SwingWorker<?, ?> first = on(() -> {
            window.tfPanel.applyPreset("ct-vessels");
            javax.swing.SwingWorker<?, ?> w = window.tfPanel.placing();
            window.tfPanel.applyPreset("Bone");
            return w;
        });
        assertNotNull(first);
        try {
            first.get(30, java.util.concurrent.TimeUnit.SECONDS);
        } catch (java.util.concurrent.CancellationException dropped) {
            // as it should be
        }
        robot.waitForIdle();
        assertEquals("Bone", tf().name());
        assertEquals("Bone", on(() -> window.tfPanel.shownName()));

        // a preset chosen in the list while another is placed: the list names the new one while it is placed
        String listed = on(() -> {
            window.tfPanel.preset.setSelectedItem("ct-soft-tissue");
            window.tfPanel.preset.setSelectedItem("ct-bone");
            return window.tfPanel.shownName() + ", placing " + (window.tfPanel.placing() != null);
        });
        assertEquals("ct-bone, placing true", listed);
        GuiTestSupport.waitFor("ct-bone placed again", 30, () -> "ct-bone".equals(tf().name()));

        // the same function shown with another histogram (the all-steps scope, or a step of a play) keeps the preset
        javax.swing.SwingWorker<?, ?> kept = on(() -> {
            window.tfPanel.applyPreset("ct-vessels");
            Dataset d = window.state.dataset();
            window.state.setDataset(d.withHistogram(d.histogram()));
            return window.tfPanel.placing();
        });
        assertNotNull(kept, "not dropped by the new dataset");
        GuiTestSupport.waitFor("ct-vessels placed", 30, () -> "ct-vessels".equals(tf().name()));

        // an edit made while a preset is placed wins over it, and the list names the edit
        javax.swing.SwingWorker<?, ?> overtaken = on(() -> {
            window.tfPanel.applyPreset("ct-bone");
            ControlPoint p = tf().point(1);
            tf().set(1, new ControlPoint(p.value(), p.color().withAlpha(0.5)));
            return window.tfPanel.placing();
        });
        List<ControlPoint> edited = points();
        overtaken.get(30, java.util.concurrent.TimeUnit.SECONDS);
        robot.waitForIdle();
        assertEquals(edited, points(), "the edit stays");
        assertEquals(TransferFunctionPanel.CUSTOM, on(() -> window.tfPanel.shownName()));

        // a preset chosen in the list and overtaken by Load..., which is then cancelled: the list names what is shown
        Path two = Files.writeString(tmp.resolve("pair.json"), "[{\"Name\": \"A\", \"RGBPoints\": [0,1,0,0, 1,1,0,0]},"
                + " {\"Name\": \"B\", \"RGBPoints\": [0,0,1,0, 1,0,1,0]}]");
        List<ControlPoint> shown = points();
        javax.swing.SwingUtilities.invokeLater(() -> {
            window.tfPanel.preset.setSelectedItem("ct-soft-tissue");
            window.tfPanel.loadPreset(two);
        });
        org.assertj.swing.fixture.JOptionPaneFixture pane = fixture.optionPane(org.assertj.swing.timing.Timeout.timeout(20_000));
        javax.swing.JButton cancel = pane.cancelButton().target();
        GuiTestSupport.click(pane.cancelButton());
        GuiTestSupport.waitFor("the question closed", 10, () -> !on(cancel::isShowing));
        robot.waitForIdle();
        assertEquals(shown, points());
        assertEquals(TransferFunctionPanel.CUSTOM, on(() -> window.tfPanel.shownName()), "not ct-soft-tissue");
    }

    @Test
    void theFieldsFollowTheSelectionAfterAPresetAndAreDisabledWithNone() {
        selectTab("Transfer function");
        fixture.spinner("tf-value").requireDisabled();
        fixture.spinner("tf-opacity").requireDisabled();
        clickPoint(10);
        ControlPoint p = tf().point(10);
        assertEquals(p.value(), on(() -> window.tfPanel.value.number()));
        assertEquals(p.color().a(), on(() -> window.tfPanel.opacity.number()));

        fixture.comboBox("tf-preset").selectItem("Bone");
        GuiTestSupport.waitFor("the Bone preset", 10, () -> "Bone".equals(tf().name()));
        // the old selection is gone with the old points: nothing shown, nothing to move by mistake
        fixture.spinner("tf-value").requireDisabled();
        fixture.spinner("tf-opacity").requireDisabled();
        fixture.button("tf-delete").requireDisabled();

        clickPoint(2);
        ControlPoint bone2 = tf().point(2);
        assertEquals(bone2.value(), on(() -> window.tfPanel.value.number()), 1e-9);
        assertEquals(bone2.color().a(), on(() -> window.tfPanel.opacity.number()), 1e-9);
        int n = tf().size();
        fixture.spinner("tf-opacity").increment();
        GuiTestSupport.waitFor("the opacity one step up", 10, () -> on(() -> Math.abs(tf().point(2).color().a() - (bone2.color().a() + 0.01)) < 1e-9));
        assertEquals(bone2.value(), tf().point(2).value(), "one click on the opacity arrow leaves the value");
        assertEquals(n, tf().size(), "no point added or duplicated");

        // the bundled presets and undo clear the selection the same way
        fixture.comboBox("tf-preset").selectItem("ct-stent");
        GuiTestSupport.waitFor("ct-stent", 10, () -> "ct-stent".equals(tf().name()));
        fixture.spinner("tf-opacity").requireDisabled();

        // 2D: widget 0 is selected on showing; removing it leaves none, and the fields go
        selectTab("2D transfer function");
        TriangleWidget w = tf2().widget(0);
        assertEquals(w.radius(), on(() -> window.tf2dPanel.radius.number()));
        assertEquals(w.baseIntensity(), on(() -> window.tf2dPanel.base.number()));
        GuiTestSupport.click(fixture.button("tf2d-remove"));
        fixture.spinner("tf2d-radius").requireDisabled();
        fixture.spinner("tf2d-intensity").requireDisabled();
        fixture.slider("tf2d-opacity").requireDisabled();
    }

    @Test
    void aPointAboveAZoomedAxisDraggedSidewaysKeepsItsOpacity() {
        selectTab("Transfer function");
        TransferFunctionView v = window.tfPanel.view;
        // an interior point well above the most zoomed axis
        GuiActionRunner.execute(() -> {
            TransferFunction f = tf();
            ControlPoint p = f.point(1);
            f.set(1, new ControlPoint(p.value(), p.color().withAlpha(0.8)));
            v.setOpacityMax(TransferFunctionView.OPACITY_ZOOMS[TransferFunctionView.OPACITY_ZOOMS.length - 1]);
            return null;
        });
        ControlPoint before = on(() -> tf().point(1));
        Point at = on(() -> new Point(v.xOf(before.value()), v.yOf(before.color().a())));
        assertEquals(on(() -> v.yOf(1)), at.y, "drawn on the axis's top");
        GuiTestSupport.Pointer pointer = GuiTestSupport.pressAt(robot, v, at, MouseButton.LEFT_BUTTON);
        // sideways, with a pixel's wobble down, as a hand drags
        pointer.moveTo(new Point(at.x + 6, at.y + 1));
        pointer.moveTo(new Point(at.x + 12, at.y + 1));
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
        GuiTestSupport.waitFor("the point to move sideways", 10, () -> on(() -> tf().point(1).value()) > before.value(),
                () -> "now " + on(() -> tf().point(1)) + ", pressed at " + pointer.pressed);
        assertEquals(0.8, on(() -> tf().point(1).color().a()), 1e-12, "the opacity stays");
    }

    @Test
    void anOutOfRangeValueIsRefusedVisiblyAndThePointStays() {
        selectTab("Transfer function");
        clickPoint(5);
        List<ControlPoint> before = points();
        // point 5 lies at 360, between 300 and 900
        fixture.spinner("tf-value").enterTextAndCommit("950");
        GuiTestSupport.waitFor("the value refused", 10, () -> on(() -> window.tfPanel.value.error() != null));
        assertEquals(before, points(), "the point did not move");
        String tip = on(() -> window.tfPanel.value.getToolTipText());
        assertTrue(tip.contains("300") && tip.contains("900"), tip);
        fixture.spinner("tf-opacity").enterTextAndCommit("1.5");
        GuiTestSupport.waitFor("the opacity refused", 10, () -> on(() -> window.tfPanel.opacity.error() != null));
        assertEquals(before, points());
        // a good value is taken and the error goes
        fixture.spinner("tf-value").enterTextAndCommit("400");
        GuiTestSupport.waitFor("the value taken", 10, () -> tf().point(5).value() == 400);
        assertNull(on(() -> window.tfPanel.value.error()));

        selectTab("2D transfer function");
        List<TriangleWidget> ws = widgets();
        fixture.spinner("tf2d-radius").enterTextAndCommit("0");
        GuiTestSupport.waitFor("radius 0 refused", 10, () -> on(() -> window.tf2dPanel.radius.error() != null));
        fixture.spinner("tf2d-intensity").enterTextAndCommit("1e6");
        GuiTestSupport.waitFor("an intensity beyond the data refused", 10, () -> on(() -> window.tf2dPanel.base.error() != null));
        fixture.spinner("tf2d-opacity-value").enterTextAndCommit("-0.1");
        GuiTestSupport.waitFor("a negative opacity refused", 10, () -> on(() -> window.tf2dPanel.opacity.error() != null));
        assertEquals(ws, widgets(), "the widget did not change");
        fixture.spinner("tf2d-radius").enterTextAndCommit("0.5");
        GuiTestSupport.waitFor("radius 0.5 taken", 10, () -> tf2().widget(0).radius() == 0.5);
        assertNull(on(() -> window.tf2dPanel.radius.error()));
    }

    @Test
    void theEndsThatSpanTheDataStayAndAnEndInsideTheDataMovesAndIsDeleted() throws Exception {
        selectTab("Transfer function");
        // the default spans the data: its ends keep their values and are not deleted, by the button or a right click
        int n = tf().size();
        clickPoint(0);
        fixture.spinner("tf-value").requireDisabled();
        fixture.button("tf-delete").requireDisabled();
        TransferFunctionView v = window.tfPanel.view;
        Point end = on(() -> new Point(v.xOf(tf().point(n - 1).value()), v.yOf(tf().point(n - 1).color().a())));
        GuiTestSupport.clickAt(robot, v, end, org.assertj.swing.core.MouseButton.RIGHT_BUTTON, 1);
        robot.waitForIdle();
        assertEquals(n, tf().size(), "a right click on the last end removes nothing");

        // a preset of absolute values inside the data's range: a point added beyond its last end is the new end, which
        // moves and is deleted as any other point
        double lo = on(() -> window.state.dataset().histogram().min());
        double hi = on(() -> window.state.dataset().histogram().max());
        double a = lo + 0.2 * (hi - lo);
        double b = lo + 0.4 * (hi - lo);
        Path file = Files.writeString(tmp.resolve("inside.json"), String.format(java.util.Locale.ROOT,
                "[{\"Name\": \"Inside\", \"RGBPoints\": [%s, 1, 0, 0, %s, 1, 1, 1], \"Points\": [%s, 0, 0.5, 0, %s, 0.2, 0.5, 0]}]",
                a, b, a, b));
        GuiActionRunner.execute(() -> window.tfPanel.loadPreset(file));
        assertEquals(2, tf().size());
        clickPoint(1);
        fixture.spinner("tf-value").requireEnabled();
        fixture.button("tf-delete").requireDisabled(); // two points stay
        Point beyond = on(() -> new Point(v.xOf(lo + 0.7 * (hi - lo)), v.yOf(0.1)));
        GuiTestSupport.clickAt(robot, v, beyond);
        GuiTestSupport.waitFor("a point beyond the last end", 10, () -> tf().size() == 3);
        assertEquals(2, on(v::selected), "the new point is the new end, and selected");
        fixture.spinner("tf-value").requireEnabled();
        double moved = lo + 0.6 * (hi - lo);
        fixture.spinner("tf-value").enterTextAndCommit(String.format(java.util.Locale.ROOT, "%s", moved));
        GuiTestSupport.waitFor("the new end moved", 10, () -> Math.abs(tf().point(2).value() - moved) < 1e-6 * (hi - lo));
        // dragged to the data's edge and back in one drag, it comes back: it is pinned only once it is left there
        Point from = on(() -> new Point(v.xOf(tf().point(2).value()), v.yOf(tf().point(2).color().a())));
        Point back = on(() -> new Point(v.xOf(lo + 0.65 * (hi - lo)), from.y));
        GuiTestSupport.Pointer pointer = GuiTestSupport.pressAt(robot, v, from, MouseButton.LEFT_BUTTON);
        pointer.moveTo(new Point(on(() -> v.plot().x + v.plot().width) + 20, from.y));
        GuiTestSupport.waitFor("the end at the edge", 10, () -> Math.abs(tf().point(2).value() - hi) < 1e-9);
        pointer.moveTo(back);
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
        double wanted = on(() -> v.valueAt(back.x));
        GuiTestSupport.waitFor("the end back inside", 10, () -> Math.abs(tf().point(2).value() - wanted) < 1e-9,
                () -> "at " + on(() -> tf().point(2).value()) + ", wanted " + wanted);
        clickPoint(2);
        GuiTestSupport.click(fixture.button("tf-delete").requireEnabled());
        GuiTestSupport.waitFor("the new end deleted", 10, () -> tf().size() == 2);
        assertEquals(b, tf().point(1).value(), 1e-9, "the old end is the end again");
    }

    @Test
    void aFileOfSeveralPresetsAsksWhichToLoadAndCancelKeepsWhatIsShown() throws Exception {
        selectTab("Transfer function");
        Path file = Files.writeString(tmp.resolve("two.json"), "[{\"Name\": \"First\", \"RGBPoints\": [0,1,0,0, 1000,1,0,0]},"
                + " {\"Name\": \"Second\", \"RGBPoints\": [0,0,0,1, 500,0,1,0, 1000,0,0,1]}]");
        javax.swing.SwingUtilities.invokeLater(() -> window.tfPanel.loadPreset(file));
        org.assertj.swing.fixture.JOptionPaneFixture pane = fixture.optionPane(org.assertj.swing.timing.Timeout.timeout(20_000));
        pane.requireMessage(java.util.regex.Pattern.compile("two.json holds 2 presets.*"));
        javax.swing.JComboBox<?> box = pane.comboBox().target();
        assertEquals(List.of("First", "Second"), on(() -> List.of(box.getItemAt(0), box.getItemAt(1))));
        GuiActionRunner.execute(() -> box.setSelectedItem("Second"));
        javax.swing.JButton ok = pane.okButton().target();
        GuiTestSupport.click(pane.okButton());
        GuiTestSupport.waitFor("the question closed", 10, () -> !on(ok::isShowing));
        GuiTestSupport.waitFor("Second loaded", 10, () -> "Second".equals(tf().name()), () -> tf().name() + "; " + GuiTestSupport.windows());
        assertEquals(3, tf().size());
        assertEquals(1.0, tf().evaluate(500).g(), 1e-12);

        List<ControlPoint> shown = points();
        javax.swing.SwingUtilities.invokeLater(() -> window.tfPanel.loadPreset(file));
        pane = fixture.optionPane(org.assertj.swing.timing.Timeout.timeout(20_000));
        javax.swing.JButton cancel = pane.cancelButton().target();
        GuiTestSupport.click(pane.cancelButton());
        GuiTestSupport.waitFor("the question closed", 10, () -> !on(cancel::isShowing));
        robot.waitForIdle();
        assertEquals("Second", tf().name());
        assertEquals(shown, points());
    }

    @Test
    void theBlendShowsThePresetsColourSpaceAndChoosingAnotherIsAnEditToUndo() throws Exception {
        selectTab("Transfer function");
        assertEquals(volvis.tf.ColourSpace.RGB, on(() -> window.tfPanel.blend.getSelectedItem()));
        Path file = Files.writeString(tmp.resolve("cw.json"), "[{\"Name\": \"Cool to Warm\", \"ColorSpace\": \"Diverging\","
                + " \"RGBPoints\": [0, 0.231373, 0.298039, 0.752941, 1000, 0.705882, 0.0156863, 0.14902]}]");
        GuiActionRunner.execute(() -> window.tfPanel.loadPreset(file));
        assertEquals(volvis.tf.ColourSpace.DIVERGING, on(() -> window.tfPanel.blend.getSelectedItem()), "the preset's space is shown");
        assertEquals(0.865003, tf().evaluate(500).g(), 2e-3, "ParaView's middle grey");

        javax.swing.JComboBox<volvis.tf.ColourSpace> box = window.tfPanel.blend;
        GuiActionRunner.execute(() -> box.setSelectedItem(volvis.tf.ColourSpace.RGB));
        GuiTestSupport.waitFor("blended in RGB", 10, () -> tf().colourSpace() == volvis.tf.ColourSpace.RGB);
        assertEquals((0.298039 + 0.0156863) / 2, tf().evaluate(500).g(), 1e-9);
        assertEquals(TransferFunctionPanel.CUSTOM, on(() -> window.tfPanel.shownName()), "an edit by hand");
        GuiTestSupport.click(fixture.button("tf-undo"));
        GuiTestSupport.waitFor("Diverging again", 10, () -> tf().colourSpace() == volvis.tf.ColourSpace.DIVERGING);
        assertEquals(volvis.tf.ColourSpace.DIVERGING, on(() -> box.getSelectedItem()));
        assertEquals("Cool to Warm", on(() -> window.tfPanel.shownName()));
        // the renderer's copy of the function blends as the editor's does, and so do a new pane's and an unlinked one's
        assertEquals(volvis.tf.ColourSpace.DIVERGING, on(() -> RenderController.snapshot(window.state.dataset()).transferFunction().colourSpace()));
        GuiActionRunner.execute(() -> window.setPaneCount(2));
        robot.waitForIdle();
        assertEquals(volvis.tf.ColourSpace.DIVERGING, on(() -> window.panes.get(1).state.dataset().transferFunction().colourSpace()),
                "a new pane's own copy");
        assertTrue(on(() -> window.panes.get(1).state.dataset().transferFunction() != window.panes.get(0).state.dataset().transferFunction()));
        GuiActionRunner.execute(() -> window.setLinkTransferFunctions(true));
        GuiActionRunner.execute(() -> window.setLinkTransferFunctions(false));
        robot.waitForIdle();
        assertEquals(volvis.tf.ColourSpace.DIVERGING, on(() -> window.panes.get(1).state.dataset().transferFunction().colourSpace()),
                "unlinked, a copy again");
        GuiActionRunner.execute(() -> window.setPaneCount(1));
    }

    @Test
    void thePresetListNamesWhatIsShownAndUnsavedEditsAreKnown() throws Exception {
        selectTab("Transfer function");
        assertEquals("Head phantom", on(() -> window.tfPanel.shownName()));
        assertFalse(on(() -> window.state.dataset().hasUnsavedEdits()));
        TransferFunctionView v = window.tfPanel.view;
        int n = tf().size();
        GuiTestSupport.clickAt(robot, v, on(() -> new Point(v.xOf(600), v.yOf(0.5))));
        GuiTestSupport.waitFor("a new point", 10, () -> tf().size() == n + 1);
        assertEquals(TransferFunctionPanel.CUSTOM, on(() -> window.tfPanel.shownName()));
        assertTrue(on(() -> window.tfPanel.hasUnsavedEdits()));

        Path saved = tmp.resolve("mine.json");
        GuiActionRunner.execute(() -> window.tfPanel.savePreset(saved));
        assertFalse(on(() -> window.tfPanel.hasUnsavedEdits()), "saved: nothing to lose");
        // named as the file's preset, as Load names it (it said Custom), and not as an edit: one undo takes back the
        // point added, and nothing is unsaved until then
        GuiTestSupport.waitFor("the saved name", 10, () -> "mine".equals(on(() -> window.tfPanel.shownName())));
        assertEquals("mine", on(() -> tf().name()));
        GuiActionRunner.execute(() -> window.tfPanel.undo());
        assertEquals(n, tf().size(), "one undo: the added point gone");
        assertTrue(on(() -> window.tfPanel.hasUnsavedEdits()), "back before the save: unsaved");
        GuiActionRunner.execute(() -> window.tfPanel.redo());
        assertEquals(n + 1, tf().size());
        assertFalse(on(() -> window.tfPanel.hasUnsavedEdits()), "redone: the saved state, its redo kept");

        fixture.comboBox("tf-preset").selectItem("Hot");
        GuiTestSupport.waitFor("Hot shown", 10, () -> "Hot".equals(on(() -> window.tfPanel.shownName())));
        fixture.comboBox("tf-preset").requireSelection("Hot");

        Path file = Files.writeString(tmp.resolve("ramp.json"),
                "[{\"Name\": \"My ramp\", \"RGBPoints\": [0, 0, 0, 0, 1500, 1, 1, 1], \"Points\": [0, 0, 0.5, 0, 1500, 0.3, 0.5, 0]}]");
        GuiActionRunner.execute(() -> window.tfPanel.loadPreset(file));
        fixture.comboBox("tf-preset").requireSelection("My ramp");
        assertEquals(2, tf().size());
        assertFalse(on(() -> window.tfPanel.hasUnsavedEdits()), "loaded: nothing to lose");

        // the 2D side counts too
        selectTab("2D transfer function");
        GuiTestSupport.click(fixture.button("tf2d-add"));
        assertTrue(on(() -> window.tf2dPanel.hasUnsavedEdits()));
        assertTrue(on(() -> window.state.dataset().hasUnsavedEdits()));

        loadDataset("fld/headsq-ct.fld");
        selectTab("Transfer function");
        GuiTestSupport.waitFor("the default named", 10, () -> DefaultTransferFunctions.NAME.equals(on(() -> window.tfPanel.shownName())));
        assertFalse(on(() -> window.state.dataset().hasUnsavedEdits()));
    }

    /**
     * Whether the Edit menu's Undo and Redo are enabled while it is open (it is opened and closed here); closed, both stay
     * enabled, so that their keys reach the editors.
     */
    private List<Boolean> editMenuEnabled() {
        return GuiActionRunner.execute(() -> {
            javax.swing.JMenu edit = null;
            for (int m = 0; m < window.getJMenuBar().getMenuCount(); m++) {
                if ("Edit".equals(window.getJMenuBar().getMenu(m).getText())) {
                    edit = window.getJMenuBar().getMenu(m);
                }
            }
            edit.setSelected(true);
            List<Boolean> open = List.of(edit.getItem(0).isEnabled(), edit.getItem(1).isEnabled());
            edit.setSelected(false);
            assertTrue(edit.getItem(0).isEnabled() && edit.getItem(1).isEnabled(), "closed, both keys work");
            return open;
        });
    }

    @Test
    void undoAndRedoRestoreTheExactPoints() {
        selectTab("Transfer function");
        TransferFunctionView v = window.tfPanel.view;
        List<List<ControlPoint>> states = new ArrayList<>();
        states.add(points());
        // nothing to undo or redo yet: the buttons and the Edit menu's items say so
        fixture.button("tf-undo").requireDisabled();
        fixture.button("tf-redo").requireDisabled();
        assertEquals(List.of(false, false), editMenuEnabled());
        // add
        GuiTestSupport.clickAt(robot, v, on(() -> new Point(v.xOf(600), v.yOf(0.5))));
        GuiTestSupport.waitFor("a new point", 10, () -> points().size() == states.get(0).size() + 1);
        states.add(points());
        // a press on the new point right after the click that made it would be a double click (the colour
        // dialog): wait out the multi-click interval first
        pauseBeyondDoubleClick();
        // one drag of many moves: one step
        int i = on(v::selected);
        Point from = on(() -> new Point(v.xOf(tf().point(i).value()), v.yOf(tf().point(i).color().a())));
        GuiTestSupport.Pointer pointer = GuiTestSupport.pressAt(robot, v, from, MouseButton.LEFT_BUTTON);
        for (int k = 1; k <= 6; k++) {
            pointer.moveTo(new Point(from.x + 5 * k, from.y - 4 * k));
        }
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
        robot.waitForIdle();
        assertFalse(points().equals(states.get(1)), "the drag moved the point");
        states.add(points());
        // delete by right click
        Point at = on(() -> new Point(v.xOf(tf().point(i).value()), v.yOf(tf().point(i).color().a())));
        GuiTestSupport.clickAt(robot, v, at, MouseButton.RIGHT_BUTTON, 1);
        GuiTestSupport.waitFor("the point removed", 10, () -> points().size() == states.get(2).size() - 1);
        states.add(points());
        // a preset
        fixture.comboBox("tf-preset").selectItem("Bone");
        GuiTestSupport.waitFor("Bone", 10, () -> "Bone".equals(tf().name()));
        states.add(points());

        robot.focusAndWaitForFocusGain(v);
        for (int k = states.size() - 2; k >= 0; k--) {
            if (k == 1) {
                fixture.menuItem("menu-undo").click();
            } else {
                ctrl(KeyEvent.VK_Z, false);
            }
            int want = k;
            GuiTestSupport.waitFor("undo to state " + k, 10, () -> points().equals(states.get(want)));
        }
        assertEquals("Head phantom", on(() -> window.tfPanel.shownName()), "undo gives back the name too");
        fixture.button("tf-undo").requireDisabled();
        fixture.button("tf-redo").requireEnabled();
        assertEquals(List.of(false, true), editMenuEnabled());
        assertTrue(on(() -> window.tfPanel.hasUnsavedEdits()), "not the preset loaded last");
        robot.focusAndWaitForFocusGain(v);
        for (int k = 1; k < states.size(); k++) {
            if (k == 2) {
                // Ctrl+Y, the other redo key, from the volume's view as well as from inside the editor
                robot.focusAndWaitForFocusGain(window.view);
                ctrl(KeyEvent.VK_Y, false);
                robot.focusAndWaitForFocusGain(v);
            } else {
                ctrl(KeyEvent.VK_Z, true);
            }
            int want = k;
            GuiTestSupport.waitFor("redo to state " + k, 10, () -> points().equals(states.get(want)));
        }
        assertEquals("Bone", on(() -> window.tfPanel.shownName()));
        assertFalse(on(() -> window.tfPanel.hasUnsavedEdits()), "back at the preset loaded last");
        fixture.button("tf-undo").requireEnabled();
        fixture.button("tf-redo").requireDisabled();

        // 2D: drag a base, add, type an opacity, remove; then all the way back and forth
        selectTab("2D transfer function");
        TransferFunction2DView v2 = window.tf2dPanel.view;
        List<List<TriangleWidget>> ws = new ArrayList<>();
        ws.add(widgets());
        TriangleWidget w0 = ws.get(0).get(0);
        fixture.button("tf2d-undo").requireDisabled();
        // something else keeps the view adjusting meanwhile (a series playing): the drag's end then changes no state
        GuiActionRunner.execute(() -> window.state.setAdjusting(true));
        Point base = on(() -> new Point(v2.xOf(w0.baseIntensity()), v2.bottom() - 2));
        GuiTestSupport.Pointer pointer2 = GuiTestSupport.pressAt(robot, v2, base, MouseButton.LEFT_BUTTON);
        for (int k = 1; k <= 5; k++) {
            pointer2.moveTo(new Point(base.x - 6 * k, base.y));
        }
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
        // the drag, the first edit, is a step to undo once it ends (with no change of the function at its end)
        GuiTestSupport.waitFor("Undo enabled after the drag", 10, () -> on(() -> window.tf2dPanel.undoButtons.undo.isEnabled()));
        GuiActionRunner.execute(() -> window.state.setAdjusting(false));
        robot.waitForIdle();
        assertFalse(widgets().equals(ws.get(0)), "the drag moved the base");
        ws.add(widgets());
        GuiTestSupport.click(fixture.button("tf2d-add"));
        GuiTestSupport.waitFor("a widget added", 10, () -> widgets().size() == ws.get(1).size() + 1);
        ws.add(widgets());
        fixture.spinner("tf2d-opacity-value").enterTextAndCommit("0.25");
        GuiTestSupport.waitFor("opacity 0.25", 10, () -> widgets().stream().anyMatch(w -> w.opacity() == 0.25));
        ws.add(widgets());
        GuiTestSupport.click(fixture.button("tf2d-remove"));
        GuiTestSupport.waitFor("a widget removed", 10, () -> widgets().size() == ws.get(3).size() - 1);
        ws.add(widgets());
        robot.focusAndWaitForFocusGain(v2);
        for (int k = ws.size() - 2; k >= 0; k--) {
            ctrl(KeyEvent.VK_Z, false);
            int want = k;
            GuiTestSupport.waitFor("2D undo to state " + k, 10, () -> widgets().equals(ws.get(want)));
        }
        assertFalse(on(() -> window.tf2dPanel.hasUnsavedEdits()));
        for (int k = 1; k < ws.size(); k++) {
            ctrl(KeyEvent.VK_Y, false);
            int want = k;
            GuiTestSupport.waitFor("2D redo to state " + k, 10, () -> widgets().equals(ws.get(want)));
        }
        // the 1D history is its own: the 2D steps left it alone
        assertEquals(states.get(states.size() - 1), points());
    }

    @Test
    void aWidgetWhoseCornersLieBeyondThePlotIsResizedByItsHandleAtThePlotsEdge() throws Exception {
        selectTab("2D transfer function");
        TransferFunction2DView v2 = window.tf2dPanel.view;
        GuiTestSupport.waitFor("the 2D histogram", 120, () -> on(() -> v2.histogram() != null));
        // the top widget (the last, which a press finds first) given a radius whose corners lie far past both sides of
        // the plot, as the data's default has on some volumes
        int top = on(() -> v2.transferFunction().size()) - 1;
        TriangleWidget w = on(() -> v2.transferFunction().widget(top));
        double wide = 3 * on(() -> (v2.histogram().maxValue() - v2.histogram().minValue()) / v2.maxGradient());
        GuiActionRunner.execute(() -> v2.transferFunction().set(top, w.withRadius(wide)));
        Rectangle plot = on(v2::plot);
        assertEquals(plot.x + plot.width, (int) on(() -> v2.cornerHandle(v2.transferFunction().widget(top), 1)), "the handle at the right edge");
        // the handle at the plot's right edge, dragged half way to the base: the corner follows the pointer
        int baseX = on(() -> v2.xOf(w.baseIntensity()));
        Point handle = new Point(plot.x + plot.width, plot.y);
        GuiTestSupport.Pointer pointer = GuiTestSupport.pressAt(robot, v2, handle, MouseButton.LEFT_BUTTON);
        int to = (handle.x + baseX) / 2;
        for (int k = 1; k <= 5; k++) {
            pointer.moveTo(new Point(handle.x + (to - handle.x) * k / 5, handle.y));
        }
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
        robot.waitForIdle();
        TriangleWidget after = on(() -> v2.transferFunction().widget(top));
        assertEquals(w.baseIntensity(), after.baseIntensity(), 0, "the base stays: the handle is the radius's, not the body's");
        double want = on(() -> Math.abs(v2.valueAt(to) - w.baseIntensity()) / v2.maxGradient());
        double pixel = on(() -> (v2.valueAt(1) - v2.valueAt(0)) / v2.maxGradient());
        assertEquals(want, after.radius(), 2 * pixel, "the corner at the pointer");
        assertEquals(to, (int) on(() -> v2.xOf(after.baseIntensity() + after.radius() * v2.maxGradient())), 2);

        // the base beyond the plot's right edge, the right corner clamped there and the left one inside: a press on the
        // clamped handle and a small move change the radius a little (the left corner jumped to the edge before)
        double beyond = on(() -> v2.histogram().maxValue() + 0.2 * (v2.histogram().maxValue() - v2.histogram().minValue()));
        double r0 = on(() -> 0.5 * (v2.histogram().maxValue() - v2.histogram().minValue()) / v2.maxGradient());
        GuiActionRunner.execute(() -> v2.transferFunction().set(top, after.withBase(beyond).withRadius(r0)));
        Point edge = new Point(plot.x + plot.width, plot.y);
        GuiTestSupport.Pointer p2 = GuiTestSupport.pressAt(robot, v2, edge, MouseButton.LEFT_BUTTON);
        p2.moveTo(new Point(edge.x - 3, edge.y));
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
        robot.waitForIdle();
        TriangleWidget moved = on(() -> v2.transferFunction().widget(top));
        assertEquals(beyond, moved.baseIntensity(), 0, "the base stays");
        double threePixels = on(() -> 3.5 * (v2.valueAt(1) - v2.valueAt(0)) / v2.maxGradient());
        assertEquals(r0, moved.radius(), threePixels, "the radius follows the pointer's motion, no jump");
    }

    @Test
    void theReadOutShowsTheValueAndCountUnderTheCursor() throws Exception {
        selectTab("Transfer function");
        TransferFunctionView v = window.tfPanel.view;
        Point at = on(() -> new Point(v.xOf(600), v.plot().y + v.plot().height / 2));
        GuiTestSupport.pointAt(robot, v, at);
        GuiTestSupport.waitFor("the read-out", 10, () -> on(() -> window.tfPanel.readout.getText()).startsWith("value "));
        String text = on(() -> window.tfPanel.readout.getText());
        double shown = Double.parseDouble(text.substring(6, text.indexOf(' ', 6)));
        double pixel = on(() -> v.valueAt(at.x + 1) - v.valueAt(at.x));
        assertEquals(600, shown, 1.5 * pixel, text);
        long count = on(() -> v.bars().counts[v.bars().barAt(v.valueAt(at.x))]);
        assertTrue(text.contains(count + " voxels"), text + " gives the count " + count);
        fixture.label("tf-readout").requireText(text);
        screenshot("tf-editor-readout");
        // the pointer resting there while the function changes under it (a point added at its value, by another hand):
        // the read-out says the opacity now, not the one the last motion read
        double before = on(() -> v.transferFunction().evaluate(v.valueAt(at.x)).a());
        GuiActionRunner.execute(() -> v.transferFunction().add(new ControlPoint(v.valueAt(at.x), new volvis.tf.TFColor(1, 1, 1, 0.9))));
        GuiTestSupport.waitFor("the read-out follows", 10, () -> !on(() -> window.tfPanel.readout.getText()).equals(text));
        assertTrue(on(() -> window.tfPanel.readout.getText()).contains("opacity 0.9"), on(() -> window.tfPanel.readout.getText())
                + " (was " + before + ")");

        // the opacity axis zooms, by its list and by the wheel over the axis
        fixture.comboBox("tf-opacity-zoom").selectItem("0 to 0.1");
        GuiTestSupport.waitFor("the axis at 0.1", 10, () -> on(v::opacityMax) == 0.1);
        assertEquals(on(() -> v.plot().y), on(() -> v.yOf(0.1)), "0.1 sits at the top");
        GuiTestSupport.pointAt(robot, v, on(() -> new Point(v.plot().x - 20, v.plot().y + v.plot().height / 2)));
        robot.rotateMouseWheel(-1);
        GuiTestSupport.waitFor("the axis at 0.01", 10, () -> on(v::opacityMax) == 0.01);
        fixture.comboBox("tf-opacity-zoom").requireSelection("0 to 0.01");

        selectTab("2D transfer function");
        TransferFunction2DView v2 = window.tf2dPanel.view;
        Point at2 = on(() -> new Point(v2.xOf(1000), v2.yOf(0)));
        GuiTestSupport.pointAt(robot, v2, at2);
        GuiTestSupport.waitFor("the 2D read-out", 10, () -> on(() -> window.tf2dPanel.readout.getText()).startsWith("value "));
        String t2 = on(() -> window.tf2dPanel.readout.getText());
        double v2shown = Double.parseDouble(t2.substring(6, t2.indexOf(' ', 6)));
        double pixel2 = on(() -> v2.valueAt(at2.x + 1) - v2.valueAt(at2.x));
        assertEquals(1000, v2shown, 1.5 * pixel2, t2);
        assertTrue(t2.contains("|∇f| 0") && t2.endsWith(" voxels"), t2);
        screenshot("tf2d-editor-readout");
    }

    /** Every showing component of {@code root} lies inside its parent and inside {@code root}. */
    private static void requireNothingClipped(Container root, String where) {
        Rectangle all = new Rectangle(0, 0, root.getWidth(), root.getHeight());
        List<Component> stack = new ArrayList<>(List.of(root.getComponents()));
        while (!stack.isEmpty()) {
            Component c = stack.remove(stack.size() - 1);
            if (!c.isShowing() || c instanceof javax.swing.CellRendererPane) {
                continue;
            }
            Rectangle inParent = new Rectangle(0, 0, c.getParent().getWidth(), c.getParent().getHeight());
            assertTrue(inParent.contains(c.getBounds()), where + ": " + name(c) + " " + c.getBounds() + " sticks out of its parent " + inParent);
            Rectangle r = SwingUtilities.convertRectangle(c.getParent(), c.getBounds(), root);
            assertTrue(all.contains(r), where + ": " + name(c) + " " + r + " sticks out of the panel " + all);
            if (c instanceof Container k && !(c instanceof javax.swing.JSpinner) && !(c instanceof javax.swing.JComboBox)) {
                stack.addAll(List.of(k.getComponents()));
            }
        }
    }

    private static String name(Component c) {
        String text = c instanceof javax.swing.AbstractButton b ? b.getText() : c instanceof javax.swing.JLabel l ? l.getText() : "";
        return c.getClass().getSimpleName() + "(" + c.getName() + " '" + text + "')";
    }

    @Test
    void nothingIsClippedAt1280x800Or1024x700() throws Exception {
        Dimension opened = on(() -> window.getSize());
        for (Dimension size : new Dimension[] {new Dimension(1280, 800), new Dimension(1024, 700), opened}) {
            fixture.resizeTo(size);
            GuiTestSupport.waitFor("the window at " + size, 10, () -> on(() -> window.getSize().equals(size)));
            String at = size == opened ? "as-opened" : size.width + "x" + size.height;
            selectTab("Transfer function");
            GuiActionRunner.execute(() -> {
                requireNothingClipped(window.tfPanel, "1D at " + at);
                JComponent delete = (JComponent) find(window.tfPanel, "tf-delete");
                JComponent log = window.tfPanel.log;
                for (JComponent c : new JComponent[] {delete, log}) {
                    Rectangle r = SwingUtilities.convertRectangle(c.getParent(), c.getBounds(), window.tfPanel);
                    assertTrue(new Rectangle(window.tfPanel.getSize()).contains(r), c.getName() + " " + r);
                }
                for (JComponent c : new JComponent[] {window.tfPanel.value, window.tfPanel.opacity, window.tf2dPanel.base,
                    window.tf2dPanel.radius, window.tf2dPanel.opacity}) {
                    assertTrue(c.getPreferredSize().width < 120, c.getName() + " is " + c.getPreferredSize().width + " px wide");
                }
                assertTrue(window.tfPanel.view.plot().height > 150, "the editor keeps room: " + window.tfPanel.view.plot());
            });
            screenshot("tf-editor-" + at);
            selectTab("2D transfer function");
            GuiActionRunner.execute(() -> {
                requireNothingClipped(window.tf2dPanel, "2D at " + at);
                assertTrue(window.tf2dPanel.view.plot().height > 150, "the 2D editor keeps room: " + window.tf2dPanel.view.plot());
            });
            screenshot("tf2d-editor-" + at);
        }
    }

    private static Component find(Container root, String name) {
        for (Component c : root.getComponents()) {
            if (name.equals(c.getName())) {
                return c;
            }
            if (c instanceof Container k) {
                Component f = find(k, name);
                if (f != null) {
                    return f;
                }
            }
        }
        return null;
    }

    /** Histogram-coloured pixels in the tallest column of the plot outside the spikes, as painted. */
    private static int tallestColumn(TransferFunctionView v) {
        return GuiActionRunner.execute(() -> {
            BufferedImage img = new BufferedImage(v.getWidth(), v.getHeight(), BufferedImage.TYPE_INT_RGB);
            java.awt.Graphics2D g = img.createGraphics();
            v.paint(g);
            g.dispose();
            Rectangle p = v.plot();
            HistogramBars bars = v.bars();
            int best = 0;
            for (int x = p.x; x < p.x + p.width; x++) {
                int b = bars.barAt(v.valueAt(x));
                if (b < 0 || bars.spike[b]) {
                    continue;
                }
                int n = 0;
                for (int y = p.y; y < p.y + p.height; y++) {
                    if ((img.getRGB(x, y) & 0xFFFFFF) == 0x6a707c) {
                        n++;
                    }
                }
                best = Math.max(best, n);
            }
            return best;
        });
    }

    @Test
    void theLinearHistogramIsNotFlattenedByABackgroundSpike() throws Exception {
        selectTab("Transfer function");
        TransferFunctionView v = window.tfPanel.view;
        assertTrue(on(v::isLogScale), "log is the default");
        // checked, so a click unchecks it
        GuiTestSupport.click(fixture.checkBox("tf-log").requireSelected());
        GuiTestSupport.waitFor("linear", 10, () -> !on(v::isLogScale));
        HistogramBars bars = on(v::bars);
        assertTrue(bars.clipped, "the phantom's background is a spike");
        assertTrue(on(v::histogramNote).contains("clipped"), on(v::histogramNote));
        int plotHeight = on(() -> v.plot().height);
        int tallest = tallestColumn(v);
        assertTrue(tallest > 0.8 * plotHeight, "the largest bin but the spikes fills the plot: " + tallest + " of " + plotHeight);
        screenshot("tf-editor-linear-phantom");

        // a CT's one-per-integer bins, most of them empty, are merged into bars the editor's width can show
        loadDataset("fld/stent-ct.fld");
        selectTab("Transfer function");
        GuiTestSupport.waitFor("the stent's histogram", 10, () -> on(() -> v.transferFunction() == window.state.dataset().transferFunction()));
        HistogramBars ct = on(v::bars);
        int width = on(() -> v.plot().width);
        assertTrue(ct.size() <= width / TransferFunctionView.BAR_PIXELS, ct.size() + " bars for " + width + " px");
        int first = 0;
        int last = ct.size() - 1;
        while (first < last && ct.counts[first] == 0) {
            first++;
        }
        while (last > first && ct.counts[last] == 0) {
            last--;
        }
        int empty = 0;
        for (int b = first; b <= last; b++) {
            empty += ct.counts[b] == 0 ? 1 : 0;
        }
        assertTrue(empty <= 0.1 * (last - first + 1), empty + " empty bars of " + (last - first + 1) + ": a comb of spikes");
        assertTrue(tallestColumn(v) > 0.8 * on(() -> v.plot().height), "the stent's linear view is not flat either");
        screenshot("tf-editor-linear-stent");
        fixture.checkBox("tf-log").check();
        screenshot("tf-editor-log-stent");
        selectTab("2D transfer function");
        screenshot("tf2d-editor-stent");
        assertNotNull(on(() -> window.tf2dPanel.view.transferFunction()));
    }

    private void pauseBeyondDoubleClick() {
        Object interval = java.awt.Toolkit.getDefaultToolkit().getDesktopProperty("awt.multiClickInterval");
        long ms = (interval instanceof Integer n ? (long) n : 500L) + 100;
        robot.waitForIdle();
        try {
            Thread.sleep(ms);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /**
     * The 1D editor without a mouse: Left and Right select points, Up and Down change the opacity, Shift+Right moves the
     * point, Insert adds one; each one step to undo; the focus shows.
     */
    @Test
    void theOneDEditorWorksFromTheKeyboard() {
        selectTab("Transfer function");
        TransferFunctionView editor = window.tfPanel.view;
        robot.focusAndWaitForFocusGain(editor);
        GuiActionRunner.execute(() -> editor.select(-1));
        TransferFunction tf = tf();
        int n = on(tf::size);
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_RIGHT);
        assertEquals(0, (int) on(editor::selected), "Right from no selection: the first point");
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_RIGHT);
        assertEquals(1, (int) on(editor::selected));
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_LEFT, java.awt.event.KeyEvent.VK_LEFT);
        assertEquals(n - 1, (int) on(editor::selected), "Left from the first: the last");
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_RIGHT, java.awt.event.KeyEvent.VK_RIGHT);
        assertEquals(1, (int) on(editor::selected));
        ControlPoint before = on(() -> tf.point(1));
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_DOWN);
        double down = before.color().a() >= 0.01 ? before.color().a() - 0.01 : 0;
        assertEquals(down, on(() -> tf.point(1).color().a()), 1e-9, "Down: a hundredth less opacity");
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_UP);
        assertEquals(Math.min(1, down + 0.01), on(() -> tf.point(1).color().a()), 1e-9);
        robot.pressKey(java.awt.event.KeyEvent.VK_SHIFT);
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_RIGHT);
        robot.releaseKey(java.awt.event.KeyEvent.VK_SHIFT);
        double moved = on(() -> tf.point(1).value());
        assertTrue(moved > before.value(), "Shift+Right moves the point on: " + before.value() + " -> " + moved);
        assertTrue(moved < on(() -> tf.point(2).value()), "and keeps it before the next");
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_INSERT);
        assertEquals(n + 1, (int) on(tf::size), "Insert adds a point");
        assertEquals(2, (int) on(editor::selected), "after the one selected, and selects it");
        // each of the four edits is a step of its own to undo
        for (int k = 0; k < 4; k++) {
            GuiActionRunner.execute(() -> window.tfPanel.undo());
        }
        assertEquals(before, on(() -> tf.point(1)), "undone back to the point as it was");
        assertEquals(n, (int) on(tf::size));
        assertTrue(on(editor::isFocusOwner), "the editor keeps the keys");
        // Insert on the last point, at the range's end: a point halfway to the one before, none on top of it
        GuiActionRunner.execute(() -> editor.select(n - 1));
        double last = on(() -> tf.point(n - 1).value());
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_INSERT, java.awt.event.KeyEvent.VK_INSERT);
        for (int k = 1; k < on(tf::size); k++) {
            int kk = k;
            assertTrue(on(() -> tf.point(kk).value() > tf.point(kk - 1).value()), "points in order, none on another: " + on(tf::points));
        }
        assertEquals(last, on(() -> tf.point(tf.size() - 1).value()), "the last stays last");
        // Shift+Left on a point nearer its neighbour than the step keeps it where it is, never moving it the other way
        GuiActionRunner.execute(() -> {
            double lo = tf.point(0).value();
            tf.set(1, new ControlPoint(lo + 1e-6 * (tf.point(tf.size() - 1).value() - lo), tf.point(1).color()));
            editor.select(1);
        });
        double near = on(() -> tf.point(1).value());
        robot.pressKey(java.awt.event.KeyEvent.VK_SHIFT);
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_LEFT);
        robot.releaseKey(java.awt.event.KeyEvent.VK_SHIFT);
        assertTrue(on(() -> tf.point(1).value()) <= near, "Shift+Left moved the point right: " + near + " -> " + on(() -> tf.point(1).value()));
    }

    /**
     * The 2D editor without a mouse, as the 1D one: Left and Right select widgets, Shift+Right moves the base, Up and Down
     * the opacity, Page Up widens; each one step to undo.
     */
    @Test
    void theTwoDEditorWorksFromTheKeyboard() {
        selectTab("2D transfer function");
        TransferFunction2DView editor = window.tf2dPanel.view;
        GuiTestSupport.waitFor("the 2D histogram", 120, () -> on(() -> editor.histogram() != null));
        TransferFunction2D tf = tf2();
        GuiActionRunner.execute(() -> tf.setWidgets(List.of(new TriangleWidget(300, 2, 0.5, 1, 1, 1), new TriangleWidget(900, 2, 0.5, 1, 1, 1))));
        robot.focusAndWaitForFocusGain(editor);
        GuiActionRunner.execute(() -> editor.select(-1));
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_RIGHT, java.awt.event.KeyEvent.VK_RIGHT);
        assertEquals(1, (int) on(editor::selected));
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_RIGHT);
        assertEquals(0, (int) on(editor::selected), "round to the first");
        TriangleWidget before = on(() -> tf.widget(0));
        robot.pressKey(java.awt.event.KeyEvent.VK_SHIFT);
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_RIGHT);
        robot.releaseKey(java.awt.event.KeyEvent.VK_SHIFT);
        assertTrue(on(() -> tf.widget(0).baseIntensity()) > before.baseIntensity(), "Shift+Right moves the base on");
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_UP);
        assertEquals(0.51, on(() -> tf.widget(0).opacity()), 1e-9);
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_PAGE_UP);
        assertEquals(2.2, on(() -> tf.widget(0).radius()), 1e-9, "Page Up widens it by a tenth");
        for (int k = 0; k < 3; k++) {
            GuiActionRunner.execute(() -> window.tf2dPanel.undo());
        }
        assertEquals(before, on(() -> tf.widget(0)), "three steps undone");
        // the base stays within the data's values however far it is moved
        double max = on(() -> editor.histogram().maxValue());
        for (int k = 0; k < 120; k++) {
            GuiActionRunner.execute(() -> editor.nudge(w -> w.withBase(Math.min(max, w.baseIntensity() + 0.01 * max))));
        }
        robot.pressKey(java.awt.event.KeyEvent.VK_SHIFT);
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_RIGHT);
        robot.releaseKey(java.awt.event.KeyEvent.VK_SHIFT);
        assertTrue(on(() -> tf.widget(0).baseIntensity()) <= max, "within the data");
    }

    /** A refused opacity put back by Escape is no edit: the preset keeps its name, and nothing is to undo or save. */
    @Test
    void aRefusedValuePutBackIsNoEdit() {
        selectTab("Transfer function");
        TransferFunction tf = tf();
        GuiActionRunner.execute(() -> window.tfPanel.view.select(1));
        String name = on(tf::name);
        boolean undoable = on(() -> tf.history().canUndo());
        NumberSpinner opacity = window.tfPanel.opacity;
        GuiActionRunner.execute(() -> opacity.setValue(2.0));
        assertTrue(on(() -> opacity.error() != null), "2 is refused");
        GuiActionRunner.execute(opacity::revert);
        assertEquals(null, on(opacity::error));
        assertEquals(name, on(tf::name), "the preset's name stays");
        assertEquals(undoable, on(() -> tf.history().canUndo()), "nothing new to undo");
        // the same value entered again is no edit either
        double a = on(() -> tf.point(1).color().a());
        GuiActionRunner.execute(() -> opacity.setValue(a));
        assertEquals(name, on(tf::name));
        assertEquals(undoable, on(() -> tf.history().canUndo()));
    }
}
