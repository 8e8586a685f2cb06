package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Dimension;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.assertj.swing.core.BasicRobot;
import org.assertj.swing.core.Robot;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.fixture.FrameFixture;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import volvis.TestData;
import volvis.render.RenderMode;
import volvis.render.RenderResult;
import volvis.render.Slice;

/** The window a user lives in: the view gets the space, the layout holds at every size, the slicer moves. */
class WindowLayoutTest {
    private Robot robot;
    private FrameFixture fixture;
    private MainWindow window;

    @BeforeEach
    void open() {
        GuiTestSupport.requireDisplay();
        robot = BasicRobot.robotWithNewAwtHierarchy();
        Path ct = TestData.dataset("fld/headsq-ct.fld");
        window = GuiActionRunner.execute(() -> MainWindow.create(ct));
        fixture = new FrameFixture(robot, window);
        fixture.show();
        GuiTestSupport.waitFor("the CT", 120, () -> onEdt(() -> window.state.dataset() != null && ct.equals(window.state.dataset().file())));
        awaitFull();
        GuiTestSupport.settle(robot, window);
    }

    @AfterEach
    void close() {
        GuiTestSupport.cleanUp(fixture, robot);
    }

    private static boolean onEdt(java.util.function.BooleanSupplier s) {
        return GuiActionRunner.execute(s::getAsBoolean);
    }

    private RenderResult awaitFull() {
        GuiTestSupport.waitFor("a full-quality frame", 120, () -> {
            VolumeView.ShownFrame f = window.view.currentFrame();
            return f != null && !f.result().interactive() && onEdt(() -> window.controller.isIdle() && !window.state.isAdjusting());
        });
        return window.view.currentFrame().result();
    }

    private void screenshot(String name) throws Exception {
        robot.waitForIdle();
        Rectangle r = GuiActionRunner.execute(() -> window.getBounds());
        BufferedImage img = new java.awt.Robot().createScreenCapture(r);
        ImageIO.write(img, "png", TestData.output("screenshots").resolve(name + ".png").toFile());
    }

    private int panelWidth() {
        return GuiActionRunner.execute(() -> window.tabs.getWidth());
    }

    private int viewWidth() {
        return GuiActionRunner.execute(() -> window.view.getWidth());
    }

    @Test
    void theViewTakesWhatTheWindowGainsOrLosesAndThePanelKeepsItsWidth() throws Exception {
        assertEquals("headsq-ct.fld — VolVis", GuiActionRunner.execute(() -> window.getTitle()));
        int panel = panelWidth();
        assertTrue(Math.abs(panel - MainWindow.PANEL_WIDTH) <= 4, "the panel starts at its width: " + panel);
        for (Dimension size : new Dimension[] {new Dimension(1920, 1080), new Dimension(1280, 800), new Dimension(1024, 700)}) {
            GuiActionRunner.execute(() -> window.setSize(size));
            robot.waitForIdle();
            GuiTestSupport.waitFor("the layout at " + size, 10, () -> Math.abs(panelWidth() - panel) <= 2);
            int view = viewWidth();
            assertTrue(view >= size.width - panel - 40, "at " + size.width + " x " + size.height + " the view is " + view + " wide");
            awaitFull();
            screenshot("window-" + size.width + "x" + size.height);
        }
        // F9 hides the panel: the view has the window
        GuiActionRunner.execute(() -> window.setSidePanelVisible(false));
        robot.waitForIdle();
        GuiTestSupport.waitFor("the view over the whole width", 10, () -> viewWidth() > 1000 - 40);
        assertFalse(GuiActionRunner.execute(() -> window.isSidePanelVisible()));
        GuiActionRunner.execute(() -> window.setSidePanelVisible(true));
        GuiTestSupport.waitFor("the panel back at its width", 10, () -> Math.abs(panelWidth() - panel) <= 2);
    }

    /** The window opens at 1240 x 780, or within a smaller screen's usable area (it opened past a 1366 x 768 laptop's). */
    @Test
    void theWindowOpensWithinTheScreen() {
        assertEquals(new java.awt.Dimension(1240, 780), MainWindow.initialSize(new java.awt.Rectangle(0, 0, 1920, 1050)));
        assertEquals(new java.awt.Dimension(1240, 728), MainWindow.initialSize(new java.awt.Rectangle(0, 40, 1366, 728)));
        assertEquals(new java.awt.Dimension(1024, 700), MainWindow.initialSize(new java.awt.Rectangle(0, 0, 1024, 700)));
        java.awt.Rectangle usable = GuiActionRunner.execute(() -> java.awt.GraphicsEnvironment.getLocalGraphicsEnvironment().getMaximumWindowBounds());
        java.awt.Dimension size = GuiActionRunner.execute(() -> window.getSize());
        assertTrue(size.width <= usable.width && size.height <= usable.height, size + " within " + usable);
    }

    /** Ctrl+Page Down goes through all five tabs in order and round again, Ctrl+Page Up back; Right and Left on the titles too. */
    @Test
    void theTabKeysGoThroughEveryTabInOrder() {
        GuiActionRunner.execute(() -> window.tabs.setSelectedIndex(0));
        robot.focusAndWaitForFocusGain(window.tabs);
        int n = GuiActionRunner.execute(() -> window.tabs.getTabCount());
        List<Integer> seen = new java.util.ArrayList<>();
        for (int i = 0; i < n; i++) {
            robot.pressKey(java.awt.event.KeyEvent.VK_CONTROL);
            robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_PAGE_DOWN);
            robot.releaseKey(java.awt.event.KeyEvent.VK_CONTROL);
            seen.add(GuiActionRunner.execute(() -> window.tabs.getSelectedIndex()));
        }
        List<Integer> want = new java.util.ArrayList<>();
        for (int i = 1; i <= n; i++) {
            want.add(i % n);
        }
        assertEquals(want, seen, "every tab in order, then the first again");
        robot.pressKey(java.awt.event.KeyEvent.VK_CONTROL);
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_PAGE_UP);
        robot.releaseKey(java.awt.event.KeyEvent.VK_CONTROL);
        assertEquals(n - 1, (int) GuiActionRunner.execute(() -> window.tabs.getSelectedIndex()), "back from the first: the last");
        robot.focusAndWaitForFocusGain(window.tabs);
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_RIGHT);
        assertEquals(0, (int) GuiActionRunner.execute(() -> window.tabs.getSelectedIndex()), "Right on the titles: round to the first");
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_RIGHT, java.awt.event.KeyEvent.VK_RIGHT, java.awt.event.KeyEvent.VK_RIGHT);
        assertEquals(3, (int) GuiActionRunner.execute(() -> window.tabs.getSelectedIndex()), "across the rows");
        // from a control inside a tab that scrolls (the Raycaster's), whose scroll pane has keys of its own for them
        GuiActionRunner.execute(() -> window.tabs.setSelectedIndex(window.tabs.indexOfTab("Raycaster")));
        javax.swing.JComponent field = ((javax.swing.JSpinner.DefaultEditor) window.raycasterPanel.windowLo.getEditor()).getTextField();
        robot.focusAndWaitForFocusGain(field);
        robot.pressKey(java.awt.event.KeyEvent.VK_CONTROL);
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_PAGE_DOWN);
        robot.releaseKey(java.awt.event.KeyEvent.VK_CONTROL);
        assertEquals(GuiActionRunner.execute(() -> window.tabs.indexOfTab("Raycaster")) + 1,
                (int) GuiActionRunner.execute(() -> window.tabs.getSelectedIndex()), "from the Raycaster tab's field to the next tab");
    }

    @Test
    void theTabsStayWhereTheyAreWhenOneOnAnotherRowIsChosen() {
        // the panel's five titles take two rows; Swing's default moves the chosen tab's row next to the page,
        // so that the tab a user reaches for next has moved
        int n = GuiActionRunner.execute(() -> window.tabs.getTabCount());
        Rectangle[] before = GuiActionRunner.execute(() -> {
            Rectangle[] r = new Rectangle[n];
            for (int i = 0; i < n; i++) {
                r[i] = window.tabs.getBoundsAt(i);
            }
            return r;
        });
        java.util.Set<Integer> rows = new java.util.HashSet<>();
        for (Rectangle r : before) {
            rows.add(r.y);
        }
        assertTrue(rows.size() > 1, "at the panel's width the tabs take more than one row: " + java.util.Arrays.toString(before));
        for (int pick = n - 1; pick >= 0; pick--) {
            int chosen = pick;
            fixture.tabbedPane().selectTab(chosen);
            robot.waitForIdle();
            for (int i = 0; i < n; i++) {
                int tab = i;
                Rectangle now = GuiActionRunner.execute(() -> window.tabs.getBoundsAt(tab));
                assertEquals(before[i], now, "tab " + i + " after choosing tab " + chosen);
            }
            assertEquals(chosen, GuiActionRunner.execute(() -> window.tabs.getSelectedIndex()));
        }
    }

    /**
     * Until a new file's first frame is drawn, the last file's image keeps its own box: the new box, in the old frame's
     * camera, ran off the view over the old image. The next frame asked for has the new box.
     */
    @Test
    void theLastImageKeepsItsOwnBoxUntilTheNewFilesFrameArrives() {
        GuiTestSupport.waitFor("a frame drawn", 60, () -> GuiActionRunner.execute(() -> window.view.drawnFrame() != null
                && window.view.drawnFrame().result() != null && !window.view.drawnFrame().result().interactive()));
        double[][] old = GuiActionRunner.execute(() -> window.view.boxOf(window.view.drawnFrame()));
        volvis.volume.Volume big = volvis.volume.Phantoms.sheppLoganHead(12);
        double[][] wanted = big.grid().worldCorners();
        // as a load does when it shows the new file, before its first frame is rendered; nothing asks for a frame here
        GuiActionRunner.execute(() -> window.view.resetCamera(big));
        assertTrue(java.util.Arrays.deepEquals(old, GuiActionRunner.execute(() -> window.view.boxOf(window.view.drawnFrame()))),
                "the drawn image keeps its box");
        assertTrue(java.util.Arrays.deepEquals(wanted, GuiActionRunner.execute(() -> window.view.cameraForFrame(64, 64).box())),
                "a frame asked for now has the new one");
        assertTrue(!java.util.Arrays.deepEquals(old, wanted), "the test's volumes differ in size");
    }

    /**
     * A step typed below the least the spinner takes is refused at Enter, visibly: a red outline and a tooltip with the
     * range, the field back at the step in force; the next accepted step clears the mark.
     */
    @Test
    void aRefusedStepIsSaidAtOnce() {
        GuiActionRunner.execute(() -> window.tabs.setSelectedIndex(window.tabs.indexOfTab("Raycaster")));
        fixture.checkBox("step-automatic").uncheck();
        javax.swing.JSpinner step = fixture.spinner("step").target();
        double before = GuiActionRunner.execute(() -> ((Number) step.getValue()).doubleValue());
        fixture.spinner("step").enterText("0.00001");
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_ENTER);
        GuiTestSupport.waitFor("the refusal", 10, () -> GuiActionRunner.execute(() -> RaycasterPanel.refusal(step)) != null);
        String why = GuiActionRunner.execute(() -> RaycasterPanel.refusal(step));
        assertTrue(why.matches("Refused: 0\\.00001 \\(it must lie in [-0-9.e]{1,9} \\.\\. [-0-9.e]{1,9}\\)"), "the range as the fields write numbers: " + why);
        assertEquals("error", GuiActionRunner.execute(() -> step.getClientProperty("JComponent.outline")));
        assertEquals(before, GuiActionRunner.execute(() -> ((Number) step.getValue()).doubleValue()), "the step in force stays");
        String shown = GuiActionRunner.execute(() -> ((javax.swing.JSpinner.DefaultEditor) step.getEditor()).getTextField().getText());
        assertEquals(before, Double.parseDouble(shown), 1e-9, "the field shows it again: " + shown);
        // an accepted step clears the mark
        fixture.spinner("step").enterTextAndCommit(String.valueOf(before * 2));
        GuiTestSupport.waitFor("the mark cleared", 10, () -> GuiActionRunner.execute(() -> RaycasterPanel.refusal(step)) == null);
        assertEquals(null, GuiActionRunner.execute(() -> step.getClientProperty("JComponent.outline")));
    }

    /**
     * Another file opens uncut: the crop box and the clipping plane set for the last one (its offset in that file's world
     * units) would hide part of the new one with nothing in the view to say why.
     */
    @Test
    void anotherFileOpensUncut() {
        GuiActionRunner.execute(() -> window.state.setSettings(window.state.settings().toBuilder()
                .crop(new volvis.render.CropBox(0, 1, 0, 1, 0, 0.5)).clip(new volvis.render.ClipPlane(true, 0, 1, 0, 10)).build()));
        Path brain = TestData.dataset("fld/mni-t1.fld");
        GuiActionRunner.execute(() -> window.load(brain));
        GuiTestSupport.waitFor("the brain shown", 120, () -> GuiActionRunner.execute(() -> brain.equals(window.state.dataset().file())));
        volvis.render.RenderSettings s = GuiActionRunner.execute(() -> window.state.settings());
        assertTrue(s.crop().isFull(), "the whole volume: " + s.crop());
        assertFalse(s.clip().enabled(), "the plane off");
        assertEquals(1.0, s.clip().ny(), 0, "its normal kept for when it is turned on again");
    }

    /** A crop entry that is not taken says why where it is seen: the reason, below the fields, is scrolled into view. */
    @Test
    void aRefusedCropSaysWhyInView() {
        fixture.resizeTo(new java.awt.Dimension(1024, 700));
        GuiActionRunner.execute(() -> window.tabs.setSelectedIndex(window.tabs.indexOfTab("Raycaster")));
        CropPanel crop = GuiActionRunner.execute(() -> window.raycasterPanel.cropping);
        GuiActionRunner.execute(() -> crop.crop[0].setValue(0.5));
        GuiActionRunner.execute(() -> crop.crop[1].setValue(0.3));
        robot.waitForIdle();
        assertTrue(GuiActionRunner.execute(() -> crop.problem.getText()).contains("Not taken"));
        GuiTestSupport.waitFor("the reason in view", 10, () -> GuiActionRunner.execute(() -> crop.problem.isShowing()
                && crop.problem.getVisibleRect().height == crop.problem.getHeight()));
    }

    /** A widget's intensity of ten million and more (a simulation's pressure) is shown whole, its exponent too. */
    @Test
    void theIntensityFieldShowsALargeNumberWhole() {
        // the 2D editor's intensity, and the 1D editor's value beside it
        for (String tab : new String[] {"2D transfer function", "Transfer function"}) {
            GuiActionRunner.execute(() -> window.tabs.setSelectedIndex(window.tabs.indexOfTab(tab)));
            NumberSpinner spinner = tab.startsWith("2D") ? window.tf2dPanel.base : window.tfPanel.value;
            for (double v : new double[] {1.89688e7, -2.41828e8, 123456.5}) {
                int[] room = GuiActionRunner.execute(() -> {
                    spinner.show(v);
                    javax.swing.JFormattedTextField f = ((javax.swing.JSpinner.DefaultEditor) spinner.getEditor()).getTextField();
                    java.awt.Insets in = f.getInsets();
                    return new int[] {f.getWidth() - in.left - in.right, f.getFontMetrics(f.getFont()).stringWidth(f.getText())};
                });
                assertTrue(room[1] <= room[0], tab + ", " + v + ": the text needs " + room[1] + " pixels, the field has " + room[0]);
            }
        }
    }

    @Test
    void theStatusSaysLoadedOnceTheImageIsOnScreen() {
        Path brain = TestData.dataset("fld/mni-t1.fld");
        GuiActionRunner.execute(() -> window.load(brain));
        GuiTestSupport.waitFor("the status to say loaded", 120, () -> fixture.label("status").text().startsWith("mni-t1.fld loaded (read"));
        VolumeView.ShownFrame f = window.view.currentFrame();
        assertFalse(f.result().interactive(), "a full frame is shown when the status says loaded");
        assertEquals(197, (int) GuiActionRunner.execute(() -> window.state.dataset().volume().nx()));
    }

    @Test
    void aLineOfVoxelsLoadsAndTheStatusSaysItsImageIsEmpty(@org.junit.jupiter.api.io.TempDir Path tmp) throws Exception {
        Path line = java.nio.file.Files.writeString(tmp.resolve("line.nrrd"),
                "NRRD0004\ntype: float\ndimension: 3\nencoding: ascii\nsizes: 1 1 6\n\n1 2 3 4 5 6\n");
        GuiActionRunner.execute(() -> window.load(line));
        GuiTestSupport.waitFor("the status to say loaded", 120, () -> fixture.label("status").text().startsWith("line.nrrd loaded"));
        assertTrue(fixture.label("status").text().startsWith("line.nrrd loaded; 1 x 1 x 6 voxels is a line, which has no area to draw (read"),
                fixture.label("status").text());
        // the rest of the note after the times, and in the tooltip, which holds the whole text
        assertTrue(fixture.label("status").text().endsWith("): the image is empty (a volume needs two or more voxels along at least two axes)"),
                fixture.label("status").text());
        assertEquals(fixture.label("status").text(), GuiActionRunner.execute(() -> fixture.label("status").target().getToolTipText()));
        // in the window of the least documented size, the message is seen whole, the times after it may be cut
        fixture.resizeTo(new Dimension(1024, 700));
        robot.waitForIdle();
        GuiTestSupport.assertLeadShown(fixture.label("status").target());
        assertEquals(6, (int) GuiActionRunner.execute(() -> window.state.dataset().volume().nz()));
    }

    @Test
    void openingAnotherFileWithUnsavedEditsAsksFirst() {
        Path brain = TestData.dataset("fld/mni-t1.fld");
        Path ct = TestData.dataset("fld/headsq-ct.fld");
        var tf = GuiActionRunner.execute(() -> window.state.dataset().transferFunction());
        GuiActionRunner.execute(() -> tf.setPoints(java.util.List.of(new volvis.tf.ControlPoint(0, new volvis.tf.TFColor(0, 0, 0, 0)),
                new volvis.tf.ControlPoint(4000, new volvis.tf.TFColor(1, 1, 1, 0.5)))));
        javax.swing.SwingUtilities.invokeLater(() -> window.load(brain));
        GuiTestSupport.answer(fixture, java.util.regex.Pattern.compile(".*headsq-ct.fld have unsaved edits.*"), false);
        robot.waitForIdle();
        assertEquals(ct, GuiActionRunner.execute(() -> window.state.dataset().file()), "No keeps the edited dataset");
        javax.swing.SwingUtilities.invokeLater(() -> window.load(brain));
        GuiTestSupport.answer(fixture, null, true);
        GuiTestSupport.waitFor("the brain after Yes", 120, () -> onEdt(() -> brain.equals(window.state.dataset().file())),
                () -> GuiActionRunner.execute(window::statusText) + "; " + GuiTestSupport.windows());
    }

    @Test
    void axialCoronalAndSagittalSlicesMoveWithTheSliderAndShowWhereTheyAre() throws Exception {
        GuiActionRunner.execute(() -> window.setMode(RenderMode.SLICER));
        GuiActionRunner.execute(() -> window.tabs.setSelectedIndex(window.tabs.indexOfTab("Raycaster")));
        fixture.comboBox("slice-axis").selectItem(3); // axial (z)
        fixture.slider("slice-position").slideTo(250);
        GuiTestSupport.waitFor("the axial slice at a quarter", 30, () -> onEdt(() -> window.state.settings().slice().axis() == Slice.Axis.Z
                && Math.abs(window.state.settings().slice().position() - 0.25) < 1e-9));
        int[] quarter = awaitFull().argb();
        fixture.label("slice-where").requireText("z = 34.5 (voxel 23 of 93)");
        fixture.slider("slice-position").slideTo(750);
        GuiTestSupport.waitFor("the axial slice at three quarters", 30, () -> onEdt(() -> Math.abs(window.state.settings().slice().position() - 0.75) < 1e-9));
        int[] threeQuarters = awaitFull().argb();
        assertFalse(java.util.Arrays.equals(quarter, threeQuarters), "another slice, another image");
        screenshot("slicer-axial");
        // a sagittal or coronal plane chosen turns the view to face it (from the default view it is edge on)
        double[][] backs = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        Slice.Axis[] listed = {Slice.Axis.X, Slice.Axis.Y, Slice.Axis.Z}; // the list's items 1 to 3
        for (int item = 1; item <= 3; item++) {
            fixture.comboBox("slice-axis").selectItem(item);
            Slice.Axis axis = listed[item - 1];
            GuiTestSupport.waitFor("the plane " + axis, 30, () -> onEdt(() -> window.state.settings().slice().axis() == axis));
            double[] m = GuiActionRunner.execute(() -> window.view.camera().modelview());
            assertArrayEquals(backs[item - 1], new double[] {m[2], m[6], m[10]}, 1e-9, axis + ": the eye on the + side of its axis");
            int[] argb = awaitFull().argb();
            long lit = java.util.Arrays.stream(argb).filter(c -> (c & 0xFFFFFF) != 0).count();
            assertTrue(lit > argb.length / 20, axis + ": the plane is seen face on, " + lit + " of " + argb.length + " pixels lit");
        }
        screenshot("slicer-sagittal-coronal-axial");
        // the plane already shown, chosen again, keeps the user's turn; Reset view faces it
        GuiActionRunner.execute(() -> window.view.camera().rotate(new double[] {0, 1, 0}, 0.5));
        double[] turned = GuiActionRunner.execute(() -> window.view.camera().modelview());
        GuiActionRunner.execute(() -> window.raycasterPanel.sliceAxis.setSelectedItem(Slice.Axis.Z));
        assertArrayEquals(turned, GuiActionRunner.execute(() -> window.view.camera().modelview()), 0, "the same plane again: no turn");
        GuiActionRunner.execute(() -> window.resetView());
        double[] reset = GuiActionRunner.execute(() -> window.view.camera().modelview());
        assertArrayEquals(new double[] {0, 0, 1}, new double[] {reset[2], reset[6], reset[10]}, 1e-9, "reset: facing z");
        // in another mode a plane is only outlined: choosing one does not turn the view, and the slicer then faces it
        GuiActionRunner.execute(() -> window.setMode(RenderMode.COMPOSITE));
        GuiActionRunner.execute(() -> window.raycasterPanel.sliceAxis.setSelectedItem(Slice.Axis.X));
        double[] outlined = GuiActionRunner.execute(() -> window.view.camera().modelview());
        assertArrayEquals(new double[] {0, 0, 1}, new double[] {outlined[2], outlined[6], outlined[10]}, 1e-9, "composite: no turn");
        GuiActionRunner.execute(() -> window.setMode(RenderMode.SLICER));
        double[] slicer = GuiActionRunner.execute(() -> window.view.camera().modelview());
        assertArrayEquals(new double[] {1, 0, 0}, new double[] {slicer[2], slicer[6], slicer[10]}, 1e-9, "the slicer with x: facing x");
        // Reset view in the slicer on x faces x, not the default view's z
        GuiActionRunner.execute(() -> window.view.camera().rotate(new double[] {0, 1, 0}, 0.7));
        GuiActionRunner.execute(() -> window.resetView());
        double[] again = GuiActionRunner.execute(() -> window.view.camera().modelview());
        assertArrayEquals(new double[] {1, 0, 0}, new double[] {again[2], again[6], again[10]}, 1e-9, "reset in the slicer on x: facing x");
        // and a new file opened in the slicer on x is seen facing x
        Path other = TestData.dataset("fld/stent-ct.fld");
        javax.swing.SwingUtilities.invokeLater(() -> window.load(other));
        GuiTestSupport.waitFor("the stent", 120, () -> onEdt(() -> other.equals(window.state.dataset().file())));
        robot.waitForIdle();
        double[] opened = GuiActionRunner.execute(() -> window.view.camera().modelview());
        assertArrayEquals(new double[] {1, 0, 0}, new double[] {opened[2], opened[6], opened[10]}, 1e-9, "a new file: facing x");
        GuiActionRunner.execute(() -> window.raycasterPanel.sliceAxis.setSelectedItem(Slice.Axis.Z));
        // in another mode the slice is outlined in the view
        GuiActionRunner.execute(() -> window.setMode(RenderMode.COMPOSITE));
        awaitFull();
        assertNotNull(GuiActionRunner.execute(() -> window.view.sliceOutline()), "the slice's outline");
        screenshot("slice-outline");
        // a head in RAS (NIfTI's world): its planes as radiologists read them, the sagittal from the patient's left (world
        // -x), the coronal from the front (+y), the axial from the feet (-z) with anterior up, whichever way it is stored
        GuiActionRunner.execute(() -> window.setMode(RenderMode.SLICER));
        GuiActionRunner.execute(() -> window.raycasterPanel.sliceAxis.setSelectedItem(Slice.Axis.X));
        Path head = TestData.dataset("nifti/avg152T1_RL.nii.gz");
        javax.swing.SwingUtilities.invokeLater(() -> window.load(head));
        GuiTestSupport.waitFor("the NIfTI head", 120, () -> onEdt(() -> head.equals(window.state.dataset().file())));
        robot.waitForIdle();
        double[][][] sides = {{{-1, 0, 0}, {0, 0, 1}}, {{0, 1, 0}, {0, 0, 1}}, {{0, 0, -1}, {0, 1, 0}}};
        for (int a = 0; a < 3; a++) {
            if (a > 0) {
                Slice.Axis axis = listed[a];
                GuiActionRunner.execute(() -> window.raycasterPanel.sliceAxis.setSelectedItem(axis));
            }
            double[] m = GuiActionRunner.execute(() -> window.view.camera().modelview());
            assertArrayEquals(sides[a][0], new double[] {m[2], m[6], m[10]}, 1e-6, listed[a] + " of a head in RAS: the eye's side");
            assertArrayEquals(sides[a][1], new double[] {m[1], m[5], m[9]}, 1e-6, listed[a] + " of a head in RAS: up");
        }
    }
}
