package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Point;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;
import javax.imageio.ImageIO;
import javax.swing.SwingUtilities;
import org.assertj.swing.core.BasicRobot;
import org.assertj.swing.core.MouseButton;
import org.assertj.swing.core.Robot;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.fixture.FrameFixture;
import org.assertj.swing.fixture.JOptionPaneFixture;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.TestData;
import volvis.render.Pixels;
import volvis.render.RenderMode;
import volvis.render.RenderResult;
import volvis.tf.ControlPoint;
import volvis.tf.TriangleWidget;

class MainWindowTest {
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
        awaitFullFrame();
        GuiTestSupport.settle(robot, window);
    }

    @AfterEach
    void close() {
        GuiTestSupport.cleanUp(fixture, robot);
    }

    /** Waits until the view shows a full-quality frame of the latest state. */
    private RenderResult awaitFullFrame() {
        GuiTestSupport.waitFor("a full-quality frame", 120, () -> {
            VolumeView.ShownFrame f = window.view.currentFrame();
            return window.state.dataset() != null && window.controller.isIdle() && f != null && !f.result().interactive()
                    && onEdt(() -> window.controller.isIdle());
        });
        return window.view.currentFrame().result();
    }

    @Test
    void theSliceKeysStepOntoWholeVoxels() throws Exception {
        int n = GuiActionRunner.execute(() -> window.state.dataset().volume().nz());
        // a z slice between voxels 10 and 11, as a plane chosen after another axis's keeps its share of the way
        GuiActionRunner.execute(() -> window.state.setSettings(window.state.settings().toBuilder().mode(volvis.render.RenderMode.SLICER)
                .slice(new volvis.render.Slice(volvis.render.Slice.Axis.Z, 10.4 / (n - 1))).build()));
        java.util.function.DoubleSupplier voxel = () -> GuiActionRunner.execute(() -> window.state.settings().slice().voxel(n));
        robot.focusAndWaitForFocusGain(window.view);
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_CLOSE_BRACKET);
        GuiTestSupport.waitFor("voxel 11", 10, () -> Math.abs(voxel.getAsDouble() - 11) < 1e-9);
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_CLOSE_BRACKET);
        GuiTestSupport.waitFor("voxel 12", 10, () -> Math.abs(voxel.getAsDouble() - 12) < 1e-9);
        for (int k = 0; k < 3; k++) {
            robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_OPEN_BRACKET);
        }
        GuiTestSupport.waitFor("voxel 9", 10, () -> Math.abs(voxel.getAsDouble() - 9) < 1e-9);
        // from between voxels, back goes to the one below
        GuiActionRunner.execute(() -> window.state.setSettings(window.state.settings().toBuilder()
                .slice(new volvis.render.Slice(volvis.render.Slice.Axis.Z, 10.4 / (n - 1))).build()));
        GuiActionRunner.execute(() -> window.raycasterPanel.nudgeSlice(-1));
        assertEquals(10, voxel.getAsDouble(), 1e-9);
        // and the ends hold
        GuiActionRunner.execute(() -> window.state.setSettings(window.state.settings().toBuilder()
                .slice(new volvis.render.Slice(volvis.render.Slice.Axis.Z, 1)).build()));
        GuiActionRunner.execute(() -> window.raycasterPanel.nudgeSlice(1));
        assertEquals(n - 1, voxel.getAsDouble(), 1e-9);
    }

    @Test
    void aSlowFullQualityFrameIsSaidToBeOnItsWay() throws Exception {
        // a cubic filter at a fine step: a full frame of the phantom takes seconds on this machine's two cores
        String before = GuiActionRunner.execute(() -> window.timingText());
        assertFalse(before.contains(MainWindow.RENDERING), before);
        long asked = System.nanoTime();
        GuiActionRunner.execute(() -> window.state.setSettings(window.state.settings().toBuilder()
                .interpolation(volvis.render.Interpolation.CUBIC_BSPLINE).step(0.05).build()));
        GuiTestSupport.waitFor("the timings saying a frame renders", 30,
                () -> GuiActionRunner.execute(() -> window.timingText()).endsWith(MainWindow.RENDERING));
        boolean pending = GuiActionRunner.execute(() -> !window.controller.isIdle());
        assertTrue(pending || System.nanoTime() - asked >= MainWindow.SLOW_FRAME_MILLIS * 1_000_000L, "said only of a frame still on its way");
        // once the frame is shown, its own figures replace the note
        GuiTestSupport.waitFor("the cubic frame", 300, () -> !GuiActionRunner.execute(() -> window.timingText()).contains(MainWindow.RENDERING)
                && onEdt(() -> window.controller.isIdle()));
        assertTrue(GuiActionRunner.execute(() -> window.timingText()).contains("full quality"), GuiActionRunner.execute(() -> window.timingText()));
    }

    private void selectTab(String title) {
        GuiActionRunner.execute(() -> window.tabs.setSelectedIndex(window.tabs.indexOfTab(title)));
        robot.waitForIdle();
    }

    private static boolean onEdt(java.util.function.BooleanSupplier s) {
        return GuiActionRunner.execute(s::getAsBoolean);
    }

    private void screenshot(String name) throws Exception {
        robot.waitForIdle();
        Rectangle r = GuiActionRunner.execute(() -> window.getBounds());
        BufferedImage img = new java.awt.Robot().createScreenCapture(r);
        ImageIO.write(img, "png", TestData.output("screenshots").resolve(name + ".png").toFile());
    }

    private static long nonBlack(RenderResult r) {
        return Arrays.stream(r.argb()).filter(p -> (p & 0xFFFFFF) != 0).count();
    }

    /** One file of every format the readers know opens in the window, shows its facts and draws something. */
    @Test
    void opensEveryFormatAndShowsItsFormatFieldsAndSteps() throws Exception {
        String[][] files = {
            {"vti/mni-tissues.vti", "VTK image data (.vti)", "t1 (of 3: t1, gm, wm)", "1", "197 x 233 x 189"},
            {"series/impact-a.pvd", "ParaView collection (.pvd)", "prs (of 7: prs, rho, tev, v02, v03, vtkValidPointMask, vtkGhostType)",
                "5 (step 0, time 14533)", "64 x 64 x 64"},
            {"series/impact-b", "numbered files", null, "5 (step 0, time 14533)", "64 x 64 x 64"},
            {"nrrd/headsq.nhdr", "NRRD", "ImageFile", "1", "64 x 64 x 93"},
            {"mhd/HeadMRVolume.mhd", "MetaImage", "MetaImage", "1", "48 x 62 x 42"},
            {"nifti/avg152T1_RL.nii.gz", "NIfTI", "NIFTI", "1", "91 x 109 x 91"},
            {"fld/stent-ct.fld", "AVS field (.fld)", "stent-ct", "1", "128 x 128 x 256"},
        };
        for (String[] f : files) {
            Path file = TestData.dataset(f[0]);
            GuiActionRunner.execute(() -> window.load(file));
            GuiTestSupport.waitFor(f[0] + " loaded", 120, () -> onEdt(() -> window.state.dataset() != null
                    && file.equals(window.state.dataset().file())));
            RenderResult r = awaitFullFrame();
            fixture.label("dataset-format").requireText(f[1]);
            if (f[2] != null) {
                fixture.label("dataset-fields").requireText(f[2]);
            }
            fixture.label("dataset-steps").requireText(f[3]);
            fixture.label("dataset-dims").requireText(f[4]);
            assertTrue(nonBlack(r) > 100, f[0] + " draws something");
            screenshot("format-" + file.getFileName().toString().replace('.', '-'));
        }
    }

    @Test
    void opensOnTheDefaultDatasetAndShowsIt() throws Exception {
        assertEquals("VolVis", window.getTitle());
        fixture.label("dataset-name").requireText("built-in head phantom");
        fixture.label("dataset-dims").requireText("128 x 128 x 128");
        RenderResult r = window.view.currentFrame().result();
        assertTrue(nonBlack(r) > r.argb().length / 20, "the phantom covers part of the view");
        java.awt.Dimension size = GuiActionRunner.execute(() -> window.view.frameSize());
        assertEquals(size.width, r.width(), "the frame fills the view");
        assertEquals(size.height, r.height());
        fixture.label("timing").requireText(java.util.regex.Pattern.compile(".*\\d+ ms.*fps.*full quality"));
        screenshot("window-default");
    }

    @Test
    void switchingEachModeChangesTheImage() throws Exception {
        List<int[]> images = new ArrayList<>();
        for (RenderMode m : RenderMode.values()) {
            // a robot click that missed its radio button can land on a tab's title (seen once in CI): the tab again
            selectTab("Raycaster");
            GuiTestSupport.click(fixture.radioButton("mode-" + m.label()));
            GuiTestSupport.waitFor("mode " + m, 30, () -> onEdt(() -> window.state.settings().mode() == m));
            RenderResult r = awaitFullFrame();
            for (int[] before : images) {
                assertFalse(Arrays.equals(before, r.argb()), m + " looks like an earlier mode");
            }
            images.add(r.argb());
            screenshot("window-" + m.label());
        }
    }

    @Test
    void theColourMapIsOfferedForTheModesThatUseItAndViridisBringsItsLegend() throws Exception {
        selectTab("Raycaster");
        for (RenderMode m : RenderMode.values()) {
            GuiTestSupport.click(fixture.radioButton("mode-" + m.label()));
            GuiTestSupport.waitFor("mode " + m, 30, () -> onEdt(() -> window.state.settings().mode() == m));
            // a robot click that missed its radio button can land on a tab's title (seen once in CI): the tab again
            selectTab("Raycaster");
            if (m.usesColourMap()) {
                fixture.comboBox("colour-map").requireEnabled();
            } else {
                fixture.comboBox("colour-map").requireDisabled();
            }
        }
        GuiTestSupport.click(fixture.radioButton("mode-mip"));
        GuiTestSupport.waitFor("MIP", 30, () -> onEdt(() -> window.state.settings().mode() == RenderMode.MIP));
        selectTab("Raycaster");
        fixture.checkBox("legend").requireNotSelected();
        fixture.comboBox("colour-map").selectItem(java.util.regex.Pattern.compile("Viridis"));
        GuiTestSupport.waitFor("viridis", 30, () -> onEdt(() -> window.state.settings().colourMap() == volvis.render.ColourMap.VIRIDIS));
        fixture.checkBox("legend").requireSelected();
        assertTrue(onEdt(() -> window.view.legend() != null), "the view draws the legend");
        RenderResult r = awaitFullFrame();
        int top = volvis.render.ColourMap.VIRIDIS.argb(1);
        assertTrue(Arrays.stream(r.argb()).anyMatch(p -> p == top) || Arrays.stream(r.argb()).anyMatch(p -> Pixels.green(p) > 150
                && Pixels.blue(p) < 100), "the frame is in viridis' colours");
        GuiTestSupport.click(fixture.checkBox("legend"));
        GuiTestSupport.waitFor("no legend", 30, () -> onEdt(() -> !window.state.settings().legend() && window.view.legend() == null));
    }

    /**
     * The slicer's window shows the values it takes from the data; typing an end makes it the user's own and changes the
     * image; "from the data" gives it back; another file starts from its own data again.
     */
    @Test
    void theSlicersWindowIsShownEditedAndStartsFromTheDataForAnotherFile() throws Exception {
        selectTab("Raycaster");
        GuiTestSupport.click(fixture.radioButton("mode-slicer"));
        GuiTestSupport.waitFor("the slicer", 30, () -> onEdt(() -> window.state.settings().mode() == RenderMode.SLICER));
        selectTab("Raycaster");
        int[] auto = awaitFullFrame().argb();
        float[] w = GuiActionRunner.execute(() -> volvis.render.ColourMap.window(window.state.dataset().volume(), window.state.settings()));
        fixture.checkBox("window-automatic").requireSelected();
        assertEquals(w[0], GuiActionRunner.execute(() -> window.raycasterPanel.windowLo.number()), 1e-3 * Math.abs(w[0]) + 1e-6);
        assertEquals(w[1], GuiActionRunner.execute(() -> window.raycasterPanel.windowHi.number()), 1e-3 * Math.abs(w[1]) + 1e-6);
        double hi = w[0] + 0.5 * (w[1] - w[0]);
        fixture.spinner("window-hi").enterTextAndCommit(NumberSpinner.format(hi));
        GuiTestSupport.waitFor("the user's window", 30, () -> onEdt(() -> !window.state.settings().window().automatic()));
        fixture.checkBox("window-automatic").requireNotSelected();
        assertEquals(hi, GuiActionRunner.execute(() -> window.state.settings().window().hi()), 1e-3 * Math.abs(hi));
        int[] narrow = awaitFullFrame().argb();
        assertTrue(Arrays.stream(narrow).filter(p -> p == 0xFFFFFFFF).count() > Arrays.stream(auto).filter(p -> p == 0xFFFFFFFF).count(),
                "half the window: more of the slice is white");
        // a high end below the low one is refused, the window kept
        fixture.spinner("window-hi").enterTextAndCommit(NumberSpinner.format(w[0] - 1));
        GuiTestSupport.waitFor("the refusal", 30, () -> onEdt(() -> window.raycasterPanel.windowHi.error() != null));
        assertEquals(hi, GuiActionRunner.execute(() -> window.state.settings().window().hi()), 1e-3 * Math.abs(hi));
        GuiTestSupport.click(fixture.checkBox("window-automatic"));
        GuiTestSupport.waitFor("from the data again", 30, () -> onEdt(() -> window.state.settings().window().automatic()));
        // the fields show the window in force again, not the refused end
        assertEquals(w[1], GuiActionRunner.execute(() -> window.raycasterPanel.windowHi.number()), 1e-3 * Math.abs(w[1]) + 1e-6);
        assertEquals(null, GuiActionRunner.execute(() -> window.raycasterPanel.windowHi.error()));
        // from the data, a low end above the high one: refused on the low end, the window still from the data, and so says the box
        fixture.spinner("window-lo").enterTextAndCommit(NumberSpinner.format(w[1] + 10));
        GuiTestSupport.waitFor("the low end refused", 30, () -> onEdt(() -> window.raycasterPanel.windowLo.error() != null));
        assertEquals(null, GuiActionRunner.execute(() -> window.raycasterPanel.windowHi.error()), "the refusal is on the end edited");
        assertTrue(onEdt(() -> window.state.settings().window().automatic()));
        fixture.checkBox("window-automatic").requireSelected();
        // the user's window again, then another file: its own window from its data
        fixture.spinner("window-hi").enterTextAndCommit(NumberSpinner.format(hi));
        GuiTestSupport.waitFor("the user's window", 30, () -> onEdt(() -> !window.state.settings().window().automatic()));
        Path other = TestData.dataset("fld/headsq-ct.fld");
        GuiActionRunner.execute(() -> window.load(other));
        GuiTestSupport.waitFor("headsq", 120, () -> onEdt(() -> window.state.dataset() != null && other.equals(window.state.dataset().file())));
        awaitFullFrame();
        assertTrue(onEdt(() -> window.state.settings().window().automatic()), "another file's window is from its data");
        fixture.checkBox("window-automatic").requireSelected();
        float[] hw = GuiActionRunner.execute(() -> volvis.render.ColourMap.window(window.state.dataset().volume(), window.state.settings()));
        assertEquals(hw[1], GuiActionRunner.execute(() -> window.raycasterPanel.windowHi.number()), 1e-3 * Math.abs(hw[1]));
        // a mode without a colour map has nothing to window
        GuiTestSupport.click(fixture.radioButton("mode-composite"));
        GuiTestSupport.waitFor("compositing", 30, () -> onEdt(() -> window.state.settings().mode() == RenderMode.COMPOSITE));
        selectTab("Raycaster");
        fixture.checkBox("window-automatic").requireDisabled();
    }

    /**
     * The menus keep desktop habits: File > Quit on Ctrl+Q (asking about unsaved edits as Close does), underlined letters,
     * the View menu's modes marked with the one shown, Help with the keys and an About box.
     */
    @Test
    void theMenusHaveQuitMnemonicsTheShownModeMarkedAndHelp() {
        int mod = java.awt.Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx();
        javax.swing.JMenuBar bar = GuiActionRunner.execute(() -> window.getJMenuBar());
        javax.swing.JMenuItem quit = fixture.menuItem("menu-quit").target();
        assertEquals(javax.swing.KeyStroke.getKeyStroke(java.awt.event.KeyEvent.VK_Q, mod), quit.getAccelerator());
        assertEquals(java.awt.event.KeyEvent.VK_Q, quit.getMnemonic());
        for (int m = 0; m < bar.getMenuCount(); m++) {
            javax.swing.JMenu menu = bar.getMenu(m);
            assertNotEquals(0, menu.getMnemonic(), menu.getText() + " has a mnemonic");
            // and every item of it, but the recent files (named by the files)
            for (int i = 0; i < menu.getItemCount(); i++) {
                javax.swing.JMenuItem it = menu.getItem(i);
                if (it != null && it != window.recentMenu) {
                    assertNotEquals(0, it.getMnemonic(), menu.getText() + " > " + it.getText() + " has a mnemonic");
                }
            }
        }
        assertEquals(List.of("File", "Edit", "View", "Help"), GuiActionRunner.execute(() -> {
            List<String> names = new ArrayList<>();
            for (int m = 0; m < bar.getMenuCount(); m++) {
                names.add(bar.getMenu(m).getText());
            }
            return names;
        }));
        GuiActionRunner.execute(() -> window.setMode(RenderMode.MIP));
        fixture.menuItemWithPath("View").click();
        assertTrue(GuiActionRunner.execute(() -> ((javax.swing.JRadioButtonMenuItem) fixture.menuItem("menu-mode-mip").target()).isSelected()));
        assertFalse(GuiActionRunner.execute(() -> ((javax.swing.JRadioButtonMenuItem) fixture.menuItem("menu-mode-slicer").target()).isSelected()));
        fixture.menuItem("menu-mode-slicer").click();
        GuiTestSupport.waitFor("the slicer from the menu", 30, () -> onEdt(() -> window.state.settings().mode() == RenderMode.SLICER));
        fixture.menuItemWithPath("Help").click();
        fixture.menuItem("menu-about").click();
        JOptionPaneFixture about = fixture.optionPane(org.assertj.swing.timing.Timeout.timeout(20000));
        about.requireMessage(java.util.regex.Pattern.compile("VolVis " + java.util.regex.Pattern.quote(volvis.Version.NUMBER) + ": .*Java .*", java.util.regex.Pattern.DOTALL));
        about.okButton().click();
    }

    @Test
    void addingAndDraggingAControlPointChangesTheImage() throws Exception {
        selectTab("Transfer function");
        int[] before = awaitFullFrame().argb();
        TransferFunctionView editor = window.tfPanel.view;
        int count = GuiActionRunner.execute(() -> window.state.dataset().transferFunction().size());
        Point at = GuiActionRunner.execute(() -> new Point(editor.xOf(600), editor.yOf(0.3)));
        GuiTestSupport.clickAt(robot, editor, at);
        GuiTestSupport.waitFor("a new point", 10, () -> onEdt(() -> window.state.dataset().transferFunction().size() == count + 1));
        int[] added = awaitFullFrame().argb();
        assertFalse(Arrays.equals(before, added), "adding a point changes the image");
        int index = GuiActionRunner.execute(() -> editor.selected());
        ControlPoint p0 = GuiActionRunner.execute(() -> window.state.dataset().transferFunction().point(index));
        Point to = GuiActionRunner.execute(() -> new Point(editor.xOf(700), editor.yOf(0.9)));
        // a press where the click just was, within the multi-click interval, would be a double click (the colour dialog)
        Object interval = java.awt.Toolkit.getDefaultToolkit().getDesktopProperty("awt.multiClickInterval");
        Thread.sleep((interval instanceof Integer n ? n : 500) + 100);
        GuiTestSupport.Pointer pointer = GuiTestSupport.pressAt(robot, editor, at, MouseButton.LEFT_BUTTON);
        pointer.moveTo(new Point((at.x + to.x) / 2, (at.y + to.y) / 2));
        pointer.moveTo(to);
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
        // the selected point (the one dragged; its index may change as points stay sorted), once the events are handled
        java.util.function.Supplier<ControlPoint> dragged0 = () -> GuiActionRunner.execute(
                () -> window.state.dataset().transferFunction().point(editor.selected()));
        GuiTestSupport.waitFor("the point to follow the drag", 10, () -> {
            ControlPoint p1 = dragged0.get();
            return p1.value() > p0.value() + 50 && p1.color().a() > 0.8;
        }, () -> "from " + p0 + " (index " + index + ") to " + dragged0.get() + "; points " + GuiActionRunner.execute(
                () -> window.state.dataset().transferFunction().points()));
        int[] dragged = awaitFullFrame().argb();
        assertFalse(Arrays.equals(added, dragged), "dragging the point changes the image");
        screenshot("window-tf-editor");
    }

    @Test
    void draggingA2DWidgetChangesTheImage() throws Exception {
        GuiActionRunner.execute(() -> window.setMode(RenderMode.TF2D));
        selectTab("2D transfer function");
        int[] before = awaitFullFrame().argb();
        TransferFunction2DView editor = window.tf2dPanel.view;
        TriangleWidget w0 = GuiActionRunner.execute(() -> window.state.dataset().transferFunction2D().widget(0));
        Point base = GuiActionRunner.execute(() -> new Point(editor.xOf(w0.baseIntensity()), editor.bottom() - 2));
        Point to = GuiActionRunner.execute(() -> new Point(editor.xOf(w0.baseIntensity() - 250), editor.bottom() - 2));
        List<String> drags = new java.util.concurrent.CopyOnWriteArrayList<>();
        java.awt.event.MouseMotionListener heard = new java.awt.event.MouseMotionAdapter() {
            @Override
            public void mouseDragged(java.awt.event.MouseEvent e) {
                drags.add(e.getX() + "," + e.getY());
            }
        };
        GuiActionRunner.execute(() -> editor.addMouseMotionListener(heard));
        GuiTestSupport.Pointer pointer = GuiTestSupport.pressAt(robot, editor, base, MouseButton.LEFT_BUTTON);
        pointer.moveTo(new Point((base.x + to.x) / 2, base.y));
        pointer.moveTo(to);
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
        // once the events are handled (they may reach the event thread after the release returns, as in the 1D test)
        java.util.function.Supplier<TriangleWidget> w1 = () -> GuiActionRunner.execute(() -> window.state.dataset().transferFunction2D().widget(0));
        GuiTestSupport.waitFor("the base to follow the drag", 10, () -> w1.get().baseIntensity() < w0.baseIntensity() - 150,
                () -> "from " + w0 + " to " + w1.get() + "; pressed at " + pointer.pressed + " for the handle at " + base.x + "," + base.y
                        + " (now " + GuiActionRunner.execute(() -> editor.xOf(w0.baseIntensity()) + "," + (editor.bottom() - 2))
                        + "), dragged through " + drags + " to " + to.x + "," + to.y);
        GuiActionRunner.execute(() -> editor.removeMouseMotionListener(heard));
        int[] after = awaitFullFrame().argb();
        assertFalse(Arrays.equals(before, after));
        screenshot("window-tf2d-editor");
    }

    @Test
    void aWidgetGrabbedInsideItsTriangleMovesWithThePointerAndDoesNotJumpToIt() throws Exception {
        selectTab("2D transfer function");
        awaitFullFrame();
        TransferFunction2DView editor = window.tf2dPanel.view;
        // widget 0 made about 160 px wide at the top, so that a press inside it is far from its base
        TriangleWidget w0 = GuiActionRunner.execute(() -> {
            var tf = window.state.dataset().transferFunction2D();
            double r = (editor.valueAt(editor.xOf(tf.widget(0).baseIntensity()) + 80) - tf.widget(0).baseIntensity()) / editor.maxGradient();
            tf.set(0, tf.widget(0).withRadius(r));
            return tf.widget(0);
        });
        int baseX = GuiActionRunner.execute(() -> editor.xOf(w0.baseIntensity()));
        int midY = GuiActionRunner.execute(() -> (editor.top() + editor.bottom()) / 2);
        // at half height the triangle is about 40 px either side of its axis: 20 px right of it is inside
        Point press = new Point(baseX + 20, midY);
        Point to = new Point(baseX + 20 - 30, midY);
        GuiTestSupport.Pointer pointer = GuiTestSupport.pressAt(robot, editor, press, MouseButton.LEFT_BUTTON);
        pointer.moveTo(new Point(baseX + 20 - 15, midY));
        pointer.moveTo(to);
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
        double expected = GuiActionRunner.execute(() -> editor.valueAt(baseX - 30));
        double pixel = GuiActionRunner.execute(() -> editor.valueAt(baseX + 1) - editor.valueAt(baseX));
        java.util.function.Supplier<TriangleWidget> w1 = () -> GuiActionRunner.execute(() -> window.state.dataset().transferFunction2D().widget(0));
        GuiTestSupport.waitFor("the base 30 px left of where it was", 10, () -> Math.abs(w1.get().baseIntensity() - expected) <= 2 * pixel,
                () -> "from " + w0 + " to " + w1.get() + ", expected a base near " + expected + "; pressed at " + pointer.pressed);
    }

    @Test
    void theRecentFilesOpenFromAnEntryNotFromBelowThemTellTwinsApartAndForgetAFileThatIsGone() throws Exception {
        // an empty list to start from (other tests' files are in it: the preferences root is the build's own)
        GuiActionRunner.execute(() -> {
            window.recent.list().forEach(window.recent::remove);
            window.updateRecentMenu();
        });
        Path a = TestData.dataset("fld/neghip.fld");
        Path twin = Files.createDirectories(tmp.resolve("copy")).resolve("neghip.fld");
        Files.copy(a, twin);
        for (Path f : List.of(a, twin)) {
            GuiActionRunner.execute(() -> window.load(f));
            GuiTestSupport.waitFor(f + " loaded", 60, () -> onEdt(() -> window.state.dataset() != null && f.equals(window.state.dataset().file())));
        }
        awaitFullFrame();
        // the menu names twins with their folders, and every entry has its whole path as the tip
        java.util.List<String> labels = GuiActionRunner.execute(() -> java.util.stream.IntStream.range(0, 2)
                .mapToObj(i -> window.recentMenu.getItem(i).getText() + " | " + window.recentMenu.getItem(i).getToolTipText()).toList());
        assertEquals("neghip.fld  (" + twin.toAbsolutePath().normalize().getParent() + ") | " + twin.toAbsolutePath().normalize(), labels.get(0));
        assertEquals("neghip.fld  (" + a.toAbsolutePath().normalize().getParent() + ") | " + a.toAbsolutePath().normalize(), labels.get(1));
        // a double click below the last entry opens nothing (JList selects the nearest row there)
        selectTab("Load");
        javax.swing.JList<Path> list = window.loadPanel.recentList();
        java.awt.Rectangle last = GuiActionRunner.execute(() -> list.getCellBounds(list.getModel().getSize() - 1, list.getModel().getSize() - 1));
        assertTrue(GuiActionRunner.execute(() -> list.getHeight()) > last.y + last.height + 10, "room below the entries");
        var shown = GuiActionRunner.execute(() -> window.state.dataset());
        robot.click(list, new Point(last.x + 10, last.y + last.height + 8), MouseButton.LEFT_BUTTON, 2);
        robot.waitForIdle();
        // no load started (on two busy cores one begun would not have finished by any fixed wait)
        assertFalse(GuiActionRunner.execute(() -> window.statusText()).startsWith("Loading"), GuiActionRunner.execute(() -> window.statusText()));
        assertSame(shown, GuiActionRunner.execute(() -> window.state.dataset()), "nothing opened");
        // Enter on an entry opens it: the first (the copy) is shown; the second, the shared one
        GuiActionRunner.execute(() -> list.setSelectedIndex(1));
        robot.focusAndWaitForFocusGain(list);
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_ENTER);
        GuiTestSupport.waitFor("the entry opened", 60, () -> onEdt(() -> a.toAbsolutePath().normalize()
                .equals(window.state.dataset().file().toAbsolutePath().normalize())));
        // the copy deleted, then opened from the list: the error, and the list forgets it
        Files.delete(twin);
        GuiActionRunner.execute(() -> window.load(twin));
        JOptionPaneFixture dialog = fixture.optionPane(org.assertj.swing.timing.Timeout.timeout(20000));
        dialog.requireErrorMessage();
        dialog.okButton().click();
        GuiTestSupport.waitFor("the gone file off the list", 10, () -> onEdt(() -> !window.recentMenu.getItem(0).getToolTipText()
                .equals(twin.toAbsolutePath().normalize().toString()) && list.getModel().getSize() >= 1
                && !list.getModel().getElementAt(0).equals(twin.toAbsolutePath().normalize())));
        assertEquals("neghip.fld", GuiActionRunner.execute(() -> window.recentMenu.getItem(0).getText()), "no twin left to tell apart");
    }

    @Test
    void aBadFileShowsTheErrorAndKeepsTheOldVolume() throws IOException {
        Path bad = Files.writeString(tmp.resolve("broken.fld"), "# AVS field file\nndim=3\ndim1=4\ndim2=4\ndim3=4\ndata=byte\n\f\fxx");
        var before = window.state.dataset();
        GuiActionRunner.execute(() -> window.load(bad));
        JOptionPaneFixture dialog = fixture.optionPane(org.assertj.swing.timing.Timeout.timeout(20000));
        dialog.requireErrorMessage();
        dialog.requireMessage(bad + ": truncated data: 4 x 4 x 4 byte samples need 64 bytes, found 2");
        dialog.okButton().click();
        assertSame(before, window.state.dataset(), "the previous dataset stays");
        fixture.label("dataset-name").requireText("built-in head phantom");
    }

    /**
     * The option pane showing {@code message}, once it shows: the one found first may be the dialog just answered, still
     * closing, rather than the one its answer opened.
     */
    private JOptionPaneFixture paneSaying(String message) {
        javax.swing.JOptionPane[] found = new javax.swing.JOptionPane[1];
        GuiTestSupport.waitFor("a dialog saying " + message, 20, () -> onEdt(() -> {
            for (java.awt.Window w : java.awt.Window.getWindows()) {
                if (w instanceof javax.swing.JDialog d && d.isShowing() && d.getContentPane().getComponentCount() > 0
                        && d.getContentPane().getComponent(0) instanceof javax.swing.JOptionPane o && message.equals(String.valueOf(o.getMessage()))) {
                    found[0] = o;
                    return true;
                }
            }
            return false;
        }));
        return new JOptionPaneFixture(robot, found[0]);
    }

    /** Save image at a size the heap cannot hold says so before a file is asked for, instead of "Java heap space" after. */
    @Test
    void savingAnImageTooLargeForTheHeapSaysSoFirst() {
        awaitFullFrame();
        javax.swing.SwingUtilities.invokeLater(window::askSaveImage);
        JOptionPaneFixture ask = fixture.optionPane(org.assertj.swing.timing.Timeout.timeout(20000));
        ask.textBox().setText("16384 x 16384");
        ask.okButton().click();
        JOptionPaneFixture error = fixture.optionPane(org.assertj.swing.timing.Timeout.timeout(20000));
        error.requireErrorMessage();
        // the tests' heap is 3 GB: an image of 16384² needs 4 GB
        error.requireMessage(java.util.regex.Pattern.compile("a 16384 x 16384 image needs 4\\.0 GB but the heap holds at most .* \\(raise -Xmx or make it smaller\\)"));
        error.okButton().click();
        // the question comes back with the size typed, to be mended; a size that is no size is said too, and asked again
        JOptionPaneFixture again = paneSaying("Image size in pixels (width x height):");
        again.textBox().requireText("16384 x 16384");
        again.textBox().setText("0 x 0");
        GuiTestSupport.click(again.okButton());
        JOptionPaneFixture range = paneSaying("the size must lie between 1 and 16384 pixels a side");
        GuiTestSupport.click(range.okButton());
        JOptionPaneFixture third = paneSaying("Image size in pixels (width x height):");
        third.textBox().requireText("0 x 0");
        GuiTestSupport.click(third.cancelButton());
        GuiTestSupport.waitFor("no dialog left", 20, () -> onEdt(() -> java.util.Arrays.stream(java.awt.Window.getWindows())
                .noneMatch(w -> w instanceof javax.swing.JDialog && w.isShowing())));
    }

    /** The next dialog starts in the folder the user went to in the Open dialog, also when the file there would not open. */
    @Test
    void theOpenDialogsFolderIsTheNextDialogsEvenWhenItsFileFails() throws IOException {
        Path folder = Files.createDirectories(tmp.resolve("elsewhere"));
        Path bad = Files.writeString(folder.resolve("broken.fld"), "# AVS field file\nndim=3\ndim1=4\ndim2=4\ndim3=4\ndata=byte\n\f\fxx");
        javax.swing.SwingUtilities.invokeLater(window::showOpenDialog);
        org.assertj.swing.fixture.JFileChooserFixture chooser = fixture.fileChooser(org.assertj.swing.timing.Timeout.timeout(20000));
        chooser.setCurrentDirectory(folder.toFile());
        chooser.selectFile(bad.toFile());
        chooser.approve();
        JOptionPaneFixture dialog = fixture.optionPane(org.assertj.swing.timing.Timeout.timeout(20000));
        dialog.requireErrorMessage();
        dialog.okButton().click();
        assertEquals(folder.toFile().getCanonicalFile(), GuiActionRunner.execute(() -> window.recent.lastFolder()).getCanonicalFile());
    }

    @Test
    void aDragInTheViewRendersAtLowResolutionAndTheFrameAfterReleaseIsFull() throws Exception {
        int shown = window.view.framesShown();
        VolumeView v = window.view;
        java.awt.Dimension d = GuiActionRunner.execute(() -> v.getSize());
        Point start = new Point(d.width / 2, d.height / 2);
        boolean[] sawInteractive = {false};
        int uploadsBefore = v.textureUploads();
        int allocationsBefore = v.textureAllocations();
        GuiTestSupport.Pointer pointer = GuiTestSupport.pressAt(robot, v, start, MouseButton.LEFT_BUTTON);
        for (int i = 1; i <= 20; i++) {
            pointer.moveTo(new Point(start.x + 6 * i, start.y + 2 * i));
            VolumeView.ShownFrame f = v.currentFrame();
            if (f != null && f.result().interactive()) {
                sawInteractive[0] = true;
            }
        }
        GuiTestSupport.waitFor("an interactive frame during the drag", 30, () -> {
            VolumeView.ShownFrame f = v.currentFrame();
            return f != null && f.result().interactive();
        });
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
        RenderResult after = awaitFullFrame();
        assertFalse(after.interactive());
        assertTrue(v.framesShown() > shown + 1);
        int uploads = v.textureUploads() - uploadsBefore;
        int allocations = v.textureAllocations() - allocationsBefore;
        assertTrue(uploads > allocations, "frames of one size reuse the texture: " + uploads + " uploads, " + allocations + " allocations");
        // and what is on screen is the last frame, not a stale texture
        GuiTestSupport.waitFor("the full frame drawn", 10, () -> v.textureUploads() > 0 && shownOnScreen(v, after));
        screenshot("window-rotated");
    }

    @Test
    void aDragKeepsToTheFrameBudgetAndTheReleaseRefinesInStagesToFullQuality() throws Exception {
        VolumeView v = window.view;
        // a budget far below a full frame: the drag goes coarse, so that the stages show
        GuiActionRunner.execute(() -> window.tabs.setSelectedIndex(window.tabs.indexOfTab("Raycaster")));
        fixture.spinner("frame-budget").select(5.0);
        GuiTestSupport.waitFor("the budget set", 10, () -> onEdt(() -> window.state.frameBudgetMillis() == 5.0));
        awaitFullFrame();
        List<String> stages = new java.util.concurrent.CopyOnWriteArrayList<>();
        javax.swing.JLabel timing = fixture.label("timing").target();
        GuiActionRunner.execute(() -> timing.addPropertyChangeListener("text", e -> {
            String t = (String) e.getNewValue();
            stages.add(t.substring(t.lastIndexOf("·") + 1).trim());
        }));
        // what the status bar said as the view first drew each frame: the full frame must not be drawn under a stage before it
        List<String> saidWhenDrawn = new java.util.concurrent.CopyOnWriteArrayList<>();
        v.setDrawnListener(f -> saidWhenDrawn.add((f.result().interactive() ? "interactive frame: " : "full frame: ") + timing.getText()));
        java.awt.Dimension d = GuiActionRunner.execute(() -> v.getSize());
        Point start = new Point(d.width / 2, d.height / 2);
        GuiTestSupport.Pointer pointer = GuiTestSupport.pressAt(robot, v, start, MouseButton.LEFT_BUTTON);
        // drag on until a few interactive frames have been shown (their jump follows the measured cost)
        long until = System.nanoTime() + 60_000_000_000L;
        for (int i = 1; stages.stream().filter(t -> t.startsWith("interactive")).count() < 3; i++) {
            assertTrue(System.nanoTime() < until, "interactive frames while dragging: " + stages);
            pointer.moveTo(new Point(start.x + 4 * (i % 40), start.y + (i % 40)));
            Thread.sleep(15);
        }
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
        awaitFullFrame();
        GuiTestSupport.waitFor("the full frame's status", 10, () -> !stages.isEmpty() && stages.get(stages.size() - 1).equals("full quality"),
                stages::toString);
        List<String> after;
        int k;
        synchronized (stages) {
            int last = 0;
            for (int i = 0; i < stages.size(); i++) {
                if (stages.get(i).startsWith("interactive")) {
                    last = i;
                }
            }
            String drag = stages.get(last);
            k = Integer.parseInt(drag.replaceFirst(".*k = (\\d+).*", "$1"));
            after = new ArrayList<>(stages.subList(last + 1, stages.size()));
        }
        // 5 ms is far below a full frame of the phantom at this size: the drag went coarse
        assertTrue(k >= 3, "the drag's jump under a 5 ms budget: " + stages);
        for (String t : stages) {
            // the ladder: beyond k = 4 the step is coarser too, and the status says by how much
            if (t.startsWith("interactive") && Integer.parseInt(t.replaceFirst(".*k = (\\d+).*", "$1")) > 4) {
                assertTrue(t.matches("interactive \\(k = \\d+, step x \\d+\\)"), "a coarse drag frame names its step: " + stages);
            }
        }
        List<String> expected = new ArrayList<>();
        for (int stage : FrameBudget.refinement(k)) {
            expected.add("refining (k = " + stage + ")");
        }
        expected.add("full quality");
        // after the last drag frame: the stages finer than its k, coarse to fine, then full quality
        assertEquals(expected, after, "stages after the release: " + stages);
        GuiTestSupport.waitFor("the full frame drawn", 10, () -> saidWhenDrawn.stream().anyMatch(t -> t.startsWith("full frame: ")),
                saidWhenDrawn::toString);
        v.setDrawnListener(f -> { });
        String fullDrawn = saidWhenDrawn.stream().filter(t -> t.startsWith("full frame: ")).reduce((a, b) -> b).orElseThrow();
        assertTrue(fullDrawn.contains("full quality"), "the status bar as the full frame was first drawn: " + saidWhenDrawn);
    }

    /**
     * True if the screen shows {@code r} in the view: of 100 pixels read back from the screen on a grid, at
     * least 90 match the frame (the box outline drawn over it covers a few).
     */
    private static boolean shownOnScreen(VolumeView v, RenderResult r) {
        Point origin = GuiActionRunner.execute(() -> v.getLocationOnScreen());
        java.awt.Dimension size = GuiActionRunner.execute(() -> v.getSize());
        if (size.width != r.width() || size.height != r.height()) {
            return false;
        }
        try {
            BufferedImage screen = new java.awt.Robot().createScreenCapture(new Rectangle(origin.x, origin.y, size.width, size.height));
            int matching = 0;
            for (int i = 0; i < 10; i++) {
                for (int j = 0; j < 10; j++) {
                    int x = (2 * i + 1) * r.width() / 20;
                    int y = (2 * j + 1) * r.height() / 20;
                    int want = r.argb()[y * r.width() + x];
                    int got = screen.getRGB(x, y);
                    boolean same = true;
                    for (int shift = 0; shift <= 16; shift += 8) {
                        same &= Math.abs(((got >> shift) & 255) - ((want >> shift) & 255)) <= 8;
                    }
                    matching += same ? 1 : 0;
                }
            }
            return matching >= 90;
        } catch (java.awt.AWTException e) {
            throw new AssertionError(e);
        }
    }

    @Test
    void theEventThreadStaysResponsiveWhileAFullFrameOfTheBrainRenders() throws Exception {
        Path brain = TestData.dataset("fld/mni-t1.fld");
        GuiActionRunner.execute(() -> window.load(brain));
        GuiTestSupport.waitFor("the brain", 60, () -> onEdt(() -> window.state.dataset().file() != null));
        awaitFullFrame();
        GuiActionRunner.execute(() -> window.setMode(RenderMode.TF2D));
        // while the full frame renders, time how late small tasks posted to the event thread run
        AtomicLong worst = new AtomicLong();
        List<Long> latencies = new ArrayList<>();
        long end = System.nanoTime() + 2_000_000_000L;
        while (System.nanoTime() < end) {
            long posted = System.nanoTime();
            SwingUtilities.invokeAndWait(() -> {
                long late = System.nanoTime() - posted;
                worst.accumulateAndGet(late, Math::max);
                latencies.add(late);
            });
            Thread.sleep(10);
        }
        assertTrue(latencies.size() > 50);
        List<Long> sorted = new ArrayList<>(latencies);
        java.util.Collections.sort(sorted);
        long p95 = sorted.get((int) (0.95 * (sorted.size() - 1)));
        // a render on the event thread would delay every probe for the frame's length; a single late
        // probe is the scheduler of a busy 2-core machine, so the bound is on the 95th percentile
        assertTrue(p95 < 100_000_000L, "event thread latency: 95th percentile " + p95 / 1e6 + " ms");
        assertTrue(worst.get() < 1_000_000_000L, "event thread latency: worst " + worst.get() / 1e6 + " ms");
        awaitFullFrame();
    }

    /**
     * At the window's first size every tab shows its controls whole: none needs a sideways scroll, and no control
     * reaches past its tab's visible width.
     */
    @Test
    void everyTabFitsThePanelsWidthAtTheWindowsFirstSize() {
        int tabs = GuiActionRunner.execute(() -> window.tabs.getTabCount());
        assertTrue(tabs >= 5, "the window's tabs: " + tabs);
        for (int t = 0; t < tabs; t++) {
            int index = t;
            GuiActionRunner.execute(() -> window.tabs.setSelectedIndex(index));
            robot.waitForIdle();
            String problem = GuiActionRunner.execute(() -> {
                java.awt.Component c = window.tabs.getComponentAt(index);
                String title = window.tabs.getTitleAt(index);
                java.awt.Container content = (java.awt.Container) c;
                int visible = c.getWidth();
                if (c instanceof javax.swing.JScrollPane sp) {
                    if (sp.getHorizontalScrollBar().isShowing()) {
                        return title + ": scrolls sideways";
                    }
                    content = (java.awt.Container) sp.getViewport().getView();
                    visible = sp.getViewport().getExtentSize().width;
                }
                return reachesPast(content, content, visible, title);
            });
            assertNull(problem, problem);
        }
    }

    /** The first visible control inside {@code c} whose right edge, in {@code root}'s coordinates, lies past {@code width}; null if none. */
    private static String reachesPast(java.awt.Container root, java.awt.Container c, int width, String title) {
        for (java.awt.Component k : c.getComponents()) {
            if (!k.isVisible()) {
                continue;
            }
            Point p = SwingUtilities.convertPoint(k.getParent(), k.getX() + k.getWidth(), 0, root);
            if (p.x > width) {
                return title + ": " + k.getClass().getSimpleName() + (k instanceof javax.swing.JLabel l ? " '" + l.getText() + "'"
                        : k instanceof javax.swing.AbstractButton b ? " '" + b.getText() + "'" : "") + " reaches " + p.x + " of " + width + " px";
            }
            if (k instanceof java.awt.Container inner && !(k instanceof javax.swing.JComboBox) && !(k instanceof javax.swing.JSpinner)) {
                String r = reachesPast(root, inner, width, title);
                if (r != null) {
                    return r;
                }
            }
        }
        return null;
    }

    /**
     * The wheel over the isosurface list scrolls the list while it has rows out of sight that way, then the
     * Raycaster tab around it: the tab's scroll does not stop dead where the list passes under the pointer.
     */
    @Test
    void theWheelOverTheIsosurfaceListScrollsTheListThenTheTab() throws InterruptedException {
        selectTab("Raycaster");
        javax.swing.JList<?> list = window.raycasterPanel.isosurfaces.list;
        for (int n = 1; n < 6; n++) {
            int want = n + 1;
            GuiTestSupport.click(fixture.button("iso-add"));
            GuiTestSupport.waitFor(want + " surfaces", 30, () -> onEdt(() -> list.getModel().getSize() == want));
        }
        javax.swing.JScrollPane tab = GuiActionRunner.execute(() ->
                (javax.swing.JScrollPane) window.tabs.getComponentAt(window.tabs.indexOfTab("Raycaster")));
        javax.swing.JScrollPane inner = GuiActionRunner.execute(() ->
                (javax.swing.JScrollPane) SwingUtilities.getAncestorOfClass(javax.swing.JScrollPane.class, list));
        // the list's top a little below the tab's top edge, with room left to scroll the tab further down
        int tabValue = GuiActionRunner.execute(() -> {
            inner.getVerticalScrollBar().setValue(0);
            list.ensureIndexIsVisible(0);
            Rectangle r = SwingUtilities.convertRectangle(inner.getParent(), inner.getBounds(), tab.getViewport().getView());
            tab.getVerticalScrollBar().setValue(Math.max(0, r.y - 20));
            return tab.getVerticalScrollBar().getValue();
        });
        robot.waitForIdle();
        assertTrue(onEdt(() -> inner.getVerticalScrollBar().isVisible()), "six surfaces in three rows: the list scrolls");
        assertTrue(onEdt(() -> tabValue + tab.getVerticalScrollBar().getVisibleAmount() < tab.getVerticalScrollBar().getMaximum()),
                "the tab can scroll further down");
        Point centre = GuiActionRunner.execute(() -> new Point(list.getVisibleRect().x + list.getVisibleRect().width / 2,
                list.getVisibleRect().y + list.getVisibleRect().height / 2));
        GuiTestSupport.pointAt(robot, list, centre);
        // a wheel turn can be lost while the pointer's move is still on its way: turned again until the list moves
        wheelUntil("the list scrolled", () -> inner.getVerticalScrollBar().getValue() > 0,
                () -> "the tab at " + tab.getVerticalScrollBar().getValue() + " from " + tabValue);
        assertEquals(tabValue, (int) GuiActionRunner.execute(() -> tab.getVerticalScrollBar().getValue()), "the tab stays while the list scrolls");
        // on to the list's end, then the tab moves
        javax.swing.JScrollBar bar = GuiActionRunner.execute(inner::getVerticalScrollBar);
        wheelUntil("the tab scrolled past the list's end", () -> tab.getVerticalScrollBar().getValue() > tabValue,
                () -> "the list at " + bar.getValue() + " of " + (bar.getMaximum() - bar.getVisibleAmount()));
        assertTrue(onEdt(() -> bar.getValue() + bar.getVisibleAmount() == bar.getMaximum()), "the list is at its end");
    }

    /** Turns the wheel a notch down at a time, at most 20 times, until {@code done} holds on the event thread. */
    private void wheelUntil(String what, java.util.function.BooleanSupplier done, java.util.function.Supplier<String> state)
            throws InterruptedException {
        for (int turn = 0; turn < 20 && !onEdt(done); turn++) {
            robot.rotateMouseWheel(1);
            robot.waitForIdle();
            long end = System.nanoTime() + 500_000_000L;
            while (System.nanoTime() < end && !onEdt(done)) {
                Thread.sleep(20);
            }
        }
        assertTrue(onEdt(done), () -> what + ": not after 20 turns of the wheel (" + GuiActionRunner.execute(state::get) + ")");
    }

    @Test
    void theIsosurfaceEditorAddsEditsAndRemovesSurfaces() throws Exception {
        selectTab("Raycaster");
        GuiTestSupport.click(fixture.radioButton("mode-iso"));
        GuiTestSupport.waitFor("iso", 30, () -> onEdt(() -> window.state.settings().mode() == RenderMode.ISO));
        int[] before = awaitFullFrame().argb();
        // the default surface is shown, and the first edit makes it explicit
        assertEquals(1, (int) GuiActionRunner.execute(() -> window.raycasterPanel.isosurfaces.list.getModel().getSize()));
        fixture.button("iso-remove").requireDisabled();
        double mid = GuiActionRunner.execute(() -> window.raycasterPanel.isosurfaces.list.getModel().getElementAt(0).value());
        double bigger = mid + 0.2 * (GuiActionRunner.execute(() -> (double) window.state.dataset().volume().max()) - mid);
        fixture.spinner("iso-value").enterTextAndCommit(Double.toString(bigger));
        GuiTestSupport.waitFor("the new isovalue", 30, () -> onEdt(() -> window.state.settings().isosurfaces().size() == 1
                && Math.abs(window.state.settings().isosurfaces().get(0).value() - bigger) < 1e-9));
        int[] edited = awaitFullFrame().argb();
        assertFalse(Arrays.equals(before, edited), "another isovalue gives another image");
        GuiTestSupport.click(fixture.button("iso-add"));
        GuiTestSupport.waitFor("two surfaces", 30, () -> onEdt(() -> window.state.settings().isosurfaces().size() == 2));
        GuiTestSupport.click(fixture.button("iso-remove").requireEnabled());
        GuiTestSupport.waitFor("one surface again", 30, () -> onEdt(() -> window.state.settings().isosurfaces().size() == 1));
        awaitFullFrame();
    }

    @Test
    void eachReconstructionFilterOnTheRaycasterTabRendersItsOwnImage() throws Exception {
        GuiActionRunner.execute(() -> window.tabs.setSelectedIndex(window.tabs.indexOfTab("Raycaster")));
        int[] trilinear = awaitFullFrame().argb();
        List<int[]> seen = new ArrayList<>();
        seen.add(trilinear);
        for (volvis.render.Interpolation in : new volvis.render.Interpolation[] {volvis.render.Interpolation.NEAREST,
            volvis.render.Interpolation.CUBIC_BSPLINE, volvis.render.Interpolation.CATMULL_ROM}) {
            GuiTestSupport.select(fixture, "interpolation", in.displayName());
            GuiTestSupport.waitFor(in + " chosen", 30, () -> onEdt(() -> window.state.settings().interpolation() == in));
            int[] img = awaitFullFrame().argb();
            for (int[] other : seen) {
                assertFalse(Arrays.equals(other, img), in + " gives an image of its own");
            }
            seen.add(img);
        }
        GuiTestSupport.select(fixture, "interpolation", volvis.render.Interpolation.TRILINEAR.displayName());
        GuiTestSupport.waitFor("trilinear again", 30, () -> onEdt(() -> window.state.settings().interpolation() == volvis.render.Interpolation.TRILINEAR));
        // jitter and all: the same settings give the same pixels again
        assertArrayEquals(trilinear, awaitFullFrame().argb(), "back to trilinear, the first image");
    }

    @Test
    void typedCropValuesAndTheClippingPlaneCutTheImageAndTheViewOutlinesTheBox() throws Exception {
        selectTab("Raycaster");
        int[] whole = awaitFullFrame().argb();
        assertNull(GuiActionRunner.execute(() -> window.view.cropOutline()), "no outline while nothing is cropped");
        fixture.spinner("crop-x1").enterTextAndCommit("0.5");
        GuiTestSupport.waitFor("the crop box", 30, () -> onEdt(() -> window.state.settings().crop().x1() == 0.5));
        int[] cropped = awaitFullFrame().argb();
        assertFalse(Arrays.equals(whole, cropped), "cropping changes the image");
        assertTrue(Arrays.stream(cropped).filter(p -> (p & 0xFFFFFF) != 0).count() < Arrays.stream(whole).filter(p -> (p & 0xFFFFFF) != 0).count(),
                "half the volume covers fewer pixels");
        double[][] outline = GuiActionRunner.execute(() -> window.view.cropOutline());
        assertNotNull(outline, "the view outlines the crop box");
        // the outline's far x face lies halfway through the volume
        double[][] corners = GuiActionRunner.execute(() -> window.state.dataset().volume().grid().worldCorners());
        assertEquals(0.5 * (corners[0][0] + corners[1][0]), outline[1][0], 1e-9);
        fixture.spinner("crop-x0").enterTextAndCommit("0.9");
        GuiTestSupport.waitFor("an empty box is refused", 30, () -> onEdt(() -> window.state.settings().crop().x0() == 0
                && ((Number) window.raycasterPanel.cropping.crop[0].getValue()).doubleValue() == 0));
        // and the panel says why (the entry went back without a word)
        String why = GuiActionRunner.execute(() -> window.raycasterPanel.cropping.problem.getText());
        assertTrue(why.contains("Not taken") && why.contains("crop box"), why);
        // every line of it shown: the label asks for the wrapped height
        GuiActionRunner.execute(() -> window.raycasterPanel.cropping.problem.scrollRectToVisible(
                new java.awt.Rectangle(0, 0, 1, window.raycasterPanel.cropping.problem.getHeight())));
        robot.waitForIdle();
        assertTrue(GuiActionRunner.execute(() -> window.raycasterPanel.cropping.problem.getHeight()) > 20, "more than one line high");
        screenshot("crop-refused");
        GuiTestSupport.click(fixture.button("crop-reset"));
        assertEquals(" ", GuiActionRunner.execute(() -> window.raycasterPanel.cropping.problem.getText()), "cleared by a good entry");
        GuiTestSupport.waitFor("the whole volume", 30, () -> onEdt(() -> window.state.settings().crop().isFull()));
        GuiTestSupport.click(fixture.checkBox("clip"));
        GuiTestSupport.waitFor("the clipping plane", 30, () -> onEdt(() -> window.state.settings().clip().enabled()));
        int[] clipped = awaitFullFrame().argb();
        assertFalse(Arrays.equals(whole, clipped), "the clipping plane changes the image");
        GuiTestSupport.click(fixture.checkBox("clip"));
        GuiTestSupport.waitFor("no clipping plane", 30, () -> onEdt(() -> !window.state.settings().clip().enabled()));
        awaitFullFrame();
    }

    @Test
    void keysInTheViewSwitchModesAndResetTheView() {
        robot.click(window.view);
        for (RenderMode m : new RenderMode[] {RenderMode.MIP, RenderMode.ISO, RenderMode.SLICER, RenderMode.TF2D, RenderMode.COMPOSITE}) {
            robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_1 + m.ordinal());
            GuiTestSupport.waitFor("mode " + m + " from its key", 10, () -> onEdt(() -> window.state.settings().mode() == m));
        }
        double[] reset = GuiActionRunner.execute(() -> window.view.cameraForFrame(100, 100).modelview());
        java.awt.Dimension d = GuiActionRunner.execute(() -> window.view.getSize());
        GuiTestSupport.Pointer pointer = GuiTestSupport.pressAt(robot, window.view, new Point(d.width / 2, d.height / 2), MouseButton.LEFT_BUTTON);
        pointer.moveTo(new Point(d.width / 2 + 80, d.height / 2 + 10));
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
        double[] turned = GuiActionRunner.execute(() -> window.view.cameraForFrame(100, 100).modelview());
        assertFalse(Arrays.equals(reset, turned), "the drag turned the view");
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_R);
        GuiTestSupport.waitFor("the reset view", 10,
                () -> Arrays.equals(reset, GuiActionRunner.execute(() -> window.view.cameraForFrame(100, 100).modelview())));
        awaitFullFrame();
    }

    @Test
    void saveImageWritesTheViewAtTheWindowSizeOrAnother() throws Exception {
        RenderResult shown = awaitFullFrame();
        Path same = tmp.resolve("same.png");
        GuiActionRunner.execute(() -> window.saveImage(same, shown.width(), shown.height())).get();
        BufferedImage a = ImageIO.read(same.toFile());
        assertEquals(shown.width(), a.getWidth());
        assertEquals(shown.argb()[shown.width() * (shown.height() / 2) + shown.width() / 2] | 0xFF000000,
                a.getRGB(shown.width() / 2, shown.height() / 2) | 0xFF000000, "the file is the frame on screen");
        Path other = tmp.resolve("other.png");
        GuiActionRunner.execute(() -> window.saveImage(other, 300, 200)).get();
        BufferedImage b = ImageIO.read(other.toFile());
        assertEquals(300, b.getWidth());
        assertEquals(200, b.getHeight());
        assertTrue((b.getRGB(150, 100) & 0xFFFFFF) != 0, "the volume is in the middle of the saved image");
        GuiTestSupport.waitFor("the status to say so", 10,
                () -> GuiActionRunner.execute(() -> fixture.label("status").text()).equals("Saved " + other));
    }

    @Test
    void anImageSavedJustAfterAnEditIsTheEditedOneNotTheFrameStillOnScreen() throws Exception {
        RenderResult shown = awaitFullFrame();
        int centre = shown.width() * (shown.height() / 2) + shown.width() / 2;
        assertTrue((shown.argb()[centre] & 0xFFFFFF) != 0, "the phantom shows at the centre");
        Path out = tmp.resolve("edited.png");
        // in one event-thread turn: every point made transparent, then Save, before the edit's frame is drawn
        GuiActionRunner.execute(() -> {
            var tf = window.state.dataset().transferFunction();
            tf.setPoints(tf.points().stream().map(q -> new volvis.tf.ControlPoint(q.value(), q.color().withAlpha(0))).toList());
            return window.saveImage(out, shown.width(), shown.height());
        }).get();
        BufferedImage img = ImageIO.read(out.toFile());
        assertEquals(0, img.getRGB(shown.width() / 2, shown.height() / 2) & 0xFFFFFF, "the saved image has the edit: nothing shows");
    }

    @Test
    void aFrameAskedForBeforeThe2DModesEmptyViewIsNotShownOverIt() throws Exception {
        RenderResult shown = awaitFullFrame();
        int w = shown.width();
        int h = shown.height();
        // a frame of the phantom, asked for now and delivered late, as the render thread does once it ends
        var stale = GuiActionRunner.execute(() -> new FrameScheduler.Request(window.controller, RenderController.snapshot(window.state.dataset()),
                window.view.cameraForFrame(w, h), w, h, window.state.settings(), false, false, false, window.controller.generation()));
        RenderResult staleImage = renderShownView(stale.scene(), stale.settings());
        assertTrue((staleImage.argb()[w * (h / 2) + w / 2] & 0xFFFFFF) != 0, "the phantom shows at the centre");
        Path file = TestData.dataset("fld/headsq-ct.fld");
        java.util.concurrent.CountDownLatch hold = holdGradientWorker();
        try {
            GuiActionRunner.execute(() -> {
                window.setMode(RenderMode.TF2D);
                window.load(file);
            });
            // the 2D mode has nothing to show before the new file's gradient: an empty view
            GuiTestSupport.waitFor("the empty view of the 2D mode", 120, () -> onEdt(() -> file.equals(window.state.dataset().file()))
                    && Arrays.stream(window.view.currentFrame().result().argb()).allMatch(p -> (p & 0xFFFFFF) == 0), this::status);
            window.controller.deliver(stale, staleImage);
            robot.waitForIdle();
            assertTrue(Arrays.stream(window.view.currentFrame().result().argb()).allMatch(p -> (p & 0xFFFFFF) == 0),
                    "the phantom's late frame is not shown under the new file's box");
        } finally {
            hold.countDown();
        }
        GuiTestSupport.waitFor("the new file in the 2D mode", 120, () -> status().startsWith("headsq-ct.fld loaded"), this::status);
    }

    @Test
    void pressingThe2DEditorBeforeItsHistogramDoesNothingAndThrowsNothing() throws Exception {
        Path file = TestData.dataset("fld/headsq-ct.fld");
        java.util.concurrent.CountDownLatch hold = holdGradientWorker();
        try {
            GuiActionRunner.execute(() -> window.load(file));
            GuiTestSupport.waitFor("the file, before its gradient", 120, () -> onEdt(() -> file.equals(window.state.dataset().file())));
            TransferFunction2DView view = window.tf2dPanel.view;
            // a widget there already (Add, or a loaded preset), and a press where the editor would draw it
            GuiActionRunner.execute(() -> {
                window.state.dataset().transferFunction2D().add(new volvis.tf.TriangleWidget(1000, 10, 0.5, 1, 1, 1));
                java.awt.event.MouseEvent press = new java.awt.event.MouseEvent(view, java.awt.event.MouseEvent.MOUSE_PRESSED,
                        System.currentTimeMillis(), java.awt.event.InputEvent.BUTTON1_DOWN_MASK, 40, 40, 1, false, java.awt.event.MouseEvent.BUTTON1);
                for (java.awt.event.MouseListener l : view.getMouseListeners()) {
                    l.mousePressed(press);
                }
                return null;
            });
            assertFalse(GuiActionRunner.execute(() -> window.state.isAdjusting()), "nothing grabbed");
        } finally {
            hold.countDown();
        }
        GuiTestSupport.waitFor("the file loaded", 120, () -> status().startsWith("headsq-ct.fld loaded"), this::status);
    }

    @Test
    void theStepControlIsInTheVolumesUnitsAndStartsFromTheAutomaticStep() throws Exception {
        // a volume of kilometre cells
        byte[] header = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 8 8 8\nspacings: 1000 1000 2000\nencoding: raw\n\n"
                .getBytes(java.nio.charset.StandardCharsets.US_ASCII);
        byte[] data = new byte[512];
        java.util.Arrays.fill(data, (byte) 100);
        Path km = tmp.resolve("km.nrrd");
        Files.write(km, java.nio.ByteBuffer.allocate(header.length + data.length).put(header).put(data).array());
        GuiActionRunner.execute(() -> window.load(km));
        GuiTestSupport.waitFor("the kilometre volume", 60, () -> onEdt(() -> km.equals(window.state.dataset().file())));
        selectTab("Raycaster");
        javax.swing.JCheckBox auto = fixture.checkBox(new org.assertj.swing.core.GenericTypeMatcher<javax.swing.JCheckBox>(javax.swing.JCheckBox.class) {
            @Override
            protected boolean isMatching(javax.swing.JCheckBox b) {
                return "automatic".equals(b.getText());
            }
        }).target();
        assertEquals(0.0, GuiActionRunner.execute(() -> window.state.settings().step()), "the automatic step");
        GuiActionRunner.execute(() -> auto.doClick());
        assertEquals(500.0, GuiActionRunner.execute(() -> window.state.settings().step()), 1e-9,
                "unticked: the step the automatic one was, half of 1000");
        // a step of the user's own, on another file's grid, comes into that grid's range: the one shown is the one used
        Path mm = TestData.dataset("fld/neghip.fld");
        GuiActionRunner.execute(() -> window.load(mm));
        GuiTestSupport.waitFor("neghip", 60, () -> onEdt(() -> mm.equals(window.state.dataset().file())));
        assertEquals(10.0, GuiActionRunner.execute(() -> window.state.settings().step()), 1e-9, "500 became ten of neghip's unit spacings");

        // spacings 0.001, 1 and 10: half the smallest (0.0005) would not render, and the control offers no less than the least
        byte[] slabHeader = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 16 16 16\nspacings: 0.001 1 10\nencoding: raw\n\n"
                .getBytes(java.nio.charset.StandardCharsets.US_ASCII);
        byte[] slabData = new byte[16 * 16 * 16];
        java.util.Arrays.fill(slabData, (byte) 100);
        Path slab = tmp.resolve("slab.nrrd");
        Files.write(slab, java.nio.ByteBuffer.allocate(slabHeader.length + slabData.length).put(slabHeader).put(slabData).array());
        GuiActionRunner.execute(() -> auto.doClick());
        assertEquals(0.0, GuiActionRunner.execute(() -> window.state.settings().step()), "automatic again");
        GuiActionRunner.execute(() -> window.load(slab));
        GuiTestSupport.waitFor("the slab", 60, () -> onEdt(() -> slab.equals(window.state.dataset().file())));
        awaitFullFrame();
        double least = GuiActionRunner.execute(() -> volvis.render.RaycastRenderer.leastStep(window.state.dataset().volume()));
        assertTrue(least > 0.0005, "the least step " + least);
        GuiActionRunner.execute(() -> auto.doClick());
        assertEquals(least, GuiActionRunner.execute(() -> window.state.settings().step()), 1e-12, "unticked: the step the renderer took");
        awaitFullFrame();
        // rendered, not refused (half the smallest spacing failed the frame: "render failed" and a dialog)
        assertNotEquals("render failed", GuiActionRunner.execute(() -> window.timingText()));
        assertTrue(GuiActionRunner.execute(() -> window.timingText()).contains("full quality"), GuiActionRunner.execute(() -> window.timingText()));
    }

    @Test
    void aCancelledLoadKeepsTheCurrentVolume() throws Exception {
        Path brain = TestData.dataset("fld/mni-t1.fld");
        var before = window.state.dataset();
        GuiActionRunner.execute(() -> {
            window.load(brain);
            // at once: doClick() holds the button down for 68 ms, time enough for a warm JVM to read the brain
            window.loadPanel.cancel.doClick(0);
        });
        GuiTestSupport.waitFor("the cancelled load to end", 30,
                () -> onEdt(() -> !window.loadPanel.cancel.isEnabled()));
        assertSame(before, window.state.dataset());
        fixture.label("status").requireText("Loading cancelled; built-in head phantom stays");
    }

    /** Holds up the gradient worker until the latch is counted down, so that a test can look at what comes before the gradient. */
    private static java.util.concurrent.CountDownLatch holdGradientWorker() {
        java.util.concurrent.CountDownLatch hold = new java.util.concurrent.CountDownLatch(1);
        Derivatives.WORKER.submit(() -> {
            hold.await();
            return null;
        });
        return hold;
    }

    private String status() {
        return GuiActionRunner.execute(() -> fixture.label("status").text());
    }

    /** What the production renderer draws for pane 0's current view with {@code scene}, at full quality. */
    private RenderResult renderShownView(volvis.render.Scene scene, volvis.render.RenderSettings s) {
        VolumeView.ShownFrame f = window.view.currentFrame();
        try (volvis.render.RaycastRenderer r = new volvis.render.RaycastRenderer()) {
            return r.render(scene, VolumeView.cameraOf(f), f.result().width(), f.result().height(), s.toBuilder().interactive(false).build());
        }
    }

    @Test
    void aFileIsShownUnshadedAtOnceAndShadedWhenItsGradientArrives() throws Exception {
        Path file = TestData.dataset("fld/headsq-ct.fld");
        // the gradient worker is held up, so that the frame before the gradient can be looked at
        java.util.concurrent.CountDownLatch hold = holdGradientWorker();
        RenderResult unshaded;
        List<String> bar = new java.util.concurrent.CopyOnWriteArrayList<>();
        GuiActionRunner.execute(() -> window.loadPanel.progress.addPropertyChangeListener("string", e -> bar.add((String) e.getNewValue())));
        try {
            GuiActionRunner.execute(() -> window.load(file));
            GuiTestSupport.waitFor("the unshaded first frame", 120, () -> status().startsWith("headsq-ct.fld shown unshaded; computing the gradient... (read"),
                    this::status);
            Dataset d = GuiActionRunner.execute(() -> window.state.dataset());
            assertNull(d.gradient(), "no gradient yet");
            assertTrue(GuiActionRunner.execute(() -> window.state.settings().shading()), "the window's setting stays shading on");
            assertFalse(onEdt(() -> window.controller.isIdle()), "a pane waiting for its gradient is not idle");
            unshaded = window.view.currentFrame().result();
            assertFalse(unshaded.interactive());
            var settings = GuiActionRunner.execute(() -> window.state.settings());
            var scene = GuiActionRunner.execute(() -> RenderController.snapshot(d));
            assertArrayEquals(renderShownView(scene, settings.toBuilder().shading(false).build()).argb(), unshaded.argb(),
                    "the first frame is the unshaded image");
            assertTrue(GuiActionRunner.execute(() -> fixture.label("timing").text()).contains("unshaded until the gradient is ready"));
            // beside that stage, in a window of the least documented size, the message is seen whole
            fixture.resizeTo(new java.awt.Dimension(1024, 700));
            robot.waitForIdle();
            GuiTestSupport.assertLeadShown(fixture.label("status").target());
            // the bar names the gradient as soon as it is asked for, while its worker has not yet begun
            assertEquals("Computing the gradient of headsq-ct.fld", GuiActionRunner.execute(() -> window.loadPanel.progress.getString()));
            assertFalse(GuiActionRunner.execute(() -> window.loadPanel.cancel.isEnabled()), "the gradient has no Cancel");
        } finally {
            hold.countDown();
        }
        GuiTestSupport.waitFor("the status to say loaded", 120, () -> status().startsWith("headsq-ct.fld loaded (read")
                && status().contains(", gradient "), this::status);
        RenderResult shaded = awaitFullFrame();
        Dataset d = GuiActionRunner.execute(() -> window.state.dataset());
        assertNotNull(d.gradient());
        var settings = GuiActionRunner.execute(() -> window.state.settings());
        var scene = GuiActionRunner.execute(() -> RenderController.snapshot(d));
        assertArrayEquals(renderShownView(scene, settings).argb(), shaded.argb(), "then the shaded image");
        assertFalse(Arrays.equals(unshaded.argb(), shaded.argb()), "shading changes the image");
        assertFalse(GuiActionRunner.execute(() -> fixture.label("timing").text()).contains("unshaded"));
        // the gradient's progress on the Load tab's bar, without a Cancel, and the bar cleared after it
        assertTrue(bar.contains("Computing the gradient of headsq-ct.fld"), "the bar named the gradient: " + bar);
        GuiTestSupport.waitFor("the bar cleared", 10, () -> GuiActionRunner.execute(() -> window.loadPanel.progress.getString()).isEmpty(),
                () -> GuiActionRunner.execute(() -> window.loadPanel.progress.getString()));
        assertFalse(GuiActionRunner.execute(() -> window.loadPanel.cancel.isEnabled()));
    }

    @Test
    void modesWithoutShadingNeverComputeTheGradientAndTheTwoDModeAsksForIt() throws Exception {
        GuiActionRunner.execute(() -> window.setMode(RenderMode.MIP));
        Path file = TestData.dataset("fld/mni-t1.fld");
        GuiActionRunner.execute(() -> window.load(file));
        GuiTestSupport.waitFor("mni-t1 loaded", 120, () -> status().startsWith("mni-t1.fld loaded (read"), this::status);
        awaitFullFrame();
        Dataset d = GuiActionRunner.execute(() -> window.state.dataset());
        assertNull(d.gradient(), "MIP needs no gradient");
        assertFalse(status().contains("gradient"), status());
        assertFalse(onEdt(() -> d.derivatives().isComputing()));
        assertEquals(0, d.transferFunction2D().size(), "the 2D function waits for the gradient");

        GuiActionRunner.execute(() -> window.setMode(RenderMode.TF2D));
        RenderResult r = awaitFullFrame();
        assertNotNull(d.gradient(), "the 2D transfer function asked for it");
        assertNotNull(d.jointHistogram());
        assertEquals(1, d.transferFunction2D().size(), "the data's default 2D widget arrived with it");
        assertFalse(d.transferFunction2D().hasUnsavedEdits(), "a default, not an edit");
        assertFalse(d.transferFunction2D().history().canUndo());
        assertTrue(nonBlack(r) > 100, "the 2D mode draws");
        assertSame(d.jointHistogram(), GuiActionRunner.execute(() -> window.tf2dPanel.view.histogram()), "the editor shows the histogram");
    }

    @Test
    void aFileOpenedOverOneWhoseGradientIsOnItsWayStopsThatGradient() throws Exception {
        Path first = TestData.dataset("fld/headsq-ct.fld");
        Path second = TestData.dataset("fld/mri-head.fld");
        java.util.concurrent.CountDownLatch hold = holdGradientWorker();
        Dataset a;
        try {
            GuiActionRunner.execute(() -> window.load(first));
            GuiTestSupport.waitFor("the first file shown unshaded", 120, () -> status().startsWith("headsq-ct.fld shown unshaded"), this::status);
            a = GuiActionRunner.execute(() -> window.state.dataset());
            assertTrue(onEdt(() -> a.derivatives().isComputing()), "its gradient is queued");
            GuiActionRunner.execute(() -> window.load(second));
            GuiTestSupport.waitFor("the second file", 120, () -> onEdt(() -> window.state.dataset() != null
                    && second.equals(window.state.dataset().file())));
            assertFalse(onEdt(() -> a.derivatives().isComputing()), "the first file's gradient is given up");
        } finally {
            hold.countDown();
        }
        GuiTestSupport.waitFor("the second file loaded", 120, () -> status().startsWith("mri-head.fld loaded (read"), this::status);
        awaitFullFrame();
        assertNotNull(GuiActionRunner.execute(() -> window.state.dataset().gradient()), "the second file is shaded");
        assertNull(a.gradient(), "the first file's gradient was never computed");
    }

    @Test
    void aModeThatNeedsTheGradientShowsAnEmptyViewUntilItComesNotTheLastFilesImage() throws Exception {
        GuiActionRunner.execute(() -> window.setMode(RenderMode.TF2D));
        RenderResult phantom = awaitFullFrame();
        assertTrue(nonBlack(phantom) > 100, "the phantom in the 2D mode");
        Path file = TestData.dataset("fld/headsq-ct.fld");
        java.util.concurrent.CountDownLatch hold = holdGradientWorker();
        try {
            GuiActionRunner.execute(() -> window.load(file));
            GuiTestSupport.waitFor("the 2D mode waiting for the gradient", 120,
                    () -> status().startsWith("computing the gradient for 2D transfer function"), this::status);
            GuiTestSupport.waitFor("an empty view", 10, () -> nonBlack(window.view.currentFrame().result()) == 0,
                    () -> nonBlack(window.view.currentFrame().result()) + " pixels not black");
        } finally {
            hold.countDown();
        }
        RenderResult r = awaitFullFrame();
        assertTrue(nonBlack(r) > 100, "the CT once its gradient is there");
    }

    /**
     * A switch to the 2D mode on the volume shown, whose gradient is still to come (or does not fit: the same path), empties
     * the view and says there is no image, instead of leaving the last mode's picture under the new mode's name.
     */
    @Test
    void switchingToAModeThatNeedsTheGradientEmptiesTheViewOfTheLastModesImage() throws Exception {
        GuiActionRunner.execute(() -> window.setMode(RenderMode.MIP));
        Path file = TestData.dataset("fld/headsq-ct.fld");
        java.util.concurrent.CountDownLatch hold = holdGradientWorker();
        try {
            GuiActionRunner.execute(() -> window.load(file));
            GuiTestSupport.waitFor("the CT's MIP", 120, () -> status().startsWith("headsq-ct.fld loaded"), this::status);
            RenderResult mip = awaitFullFrame();
            assertTrue(nonBlack(mip) > 100, "the CT's MIP");
            GuiActionRunner.execute(() -> window.setMode(RenderMode.TF2D));
            GuiTestSupport.waitFor("an empty view, not the MIP", 10, () -> nonBlack(window.view.currentFrame().result()) == 0,
                    () -> nonBlack(window.view.currentFrame().result()) + " pixels not black");
            assertEquals("no image", GuiActionRunner.execute(() -> fixture.label("timing").text()));
            assertTrue(status().startsWith("computing the gradient for 2D transfer function"), status());
        } finally {
            hold.countDown();
        }
        RenderResult r = awaitFullFrame();
        assertTrue(nonBlack(r) > 100, "the 2D mode's image once the gradient is there");
    }
}
