package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Point;
import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.atomic.AtomicLong;
import javax.imageio.ImageIO;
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
import volvis.render.RenderResult;
import volvis.tf.ControlPoint;
import volvis.tf.TFColor;

/** Exploring a run: fields, time steps, playing, and panes side by side (the report's section 4). */
class ExploreWindowTest {
    private Robot robot;
    private FrameFixture fixture;
    private MainWindow window;

    @TempDir
    Path tmp;

    @BeforeEach
    void open() {
        GuiTestSupport.requireDisplay();
        robot = BasicRobot.robotWithNewAwtHierarchy();
        Path run = TestData.dataset("series/impact-a.pvd");
        window = GuiActionRunner.execute(() -> MainWindow.create(run));
        fixture = new FrameFixture(robot, window);
        fixture.show();
        GuiTestSupport.waitFor("the run", 120, () -> onEdt(() -> window.state.dataset() != null && run.equals(window.state.dataset().file())));
        awaitFull(window.panes.get(0));
        GuiTestSupport.settle(robot, window);
    }

    @AfterEach
    void close() {
        GuiTestSupport.cleanUp(fixture, robot);
    }

    private static boolean onEdt(java.util.function.BooleanSupplier s) {
        return GuiActionRunner.execute(s::getAsBoolean);
    }

    private RenderResult awaitFull(Pane p) {
        GuiTestSupport.waitFor("a full-quality frame", 120, () -> {
            VolumeView.ShownFrame f = p.view.currentFrame();
            return f != null && !f.result().interactive() && onEdt(() -> p.controller.isIdle() && !p.state.isAdjusting()
                    && (p.stepLoading == null || p.stepLoading.isDone()));
        });
        return p.view.currentFrame().result();
    }

    private void screenshot(String name) throws Exception {
        robot.waitForIdle();
        Rectangle r = GuiActionRunner.execute(() -> window.getBounds());
        BufferedImage img = new java.awt.Robot().createScreenCapture(r);
        ImageIO.write(img, "png", TestData.output("screenshots").resolve(name + ".png").toFile());
    }

    private void selectTab(String title) {
        GuiActionRunner.execute(() -> window.tabs.setSelectedIndex(window.tabs.indexOfTab(title)));
        robot.waitForIdle();
    }

    @Test
    void theFieldChooserAndTimeSliderChangeTheImageKeepTheCameraAndEachFieldsTransferFunction() throws Exception {
        selectTab("Explore");
        Pane p = window.panes.get(0);
        fixture.comboBox("explore-field").selectItem("tev");
        GuiTestSupport.waitFor("tev", 60, () -> onEdt(() -> p.state.dataset().field().equals("tev")));
        int[] tev0 = awaitFull(p).argb();
        double[] camera = GuiActionRunner.execute(() -> p.view.camera().modelview());
        fixture.slider("explore-time").slideTo(4);
        GuiTestSupport.waitFor("step 4", 60, () -> onEdt(() -> p.state.dataset().step() == 4));
        int[] tev4 = awaitFull(p).argb();
        assertFalse(java.util.Arrays.equals(tev0, tev4), "step 4 draws another image than step 0");
        assertArrayEquals(camera, GuiActionRunner.execute(() -> p.view.camera().modelview()), "the camera stays");
        fixture.label("explore-time-label").requireText("step 4 of 5,  t = 39476");
        screenshot("explore-tev-step4");

        // the user's tev transfer function survives a visit to v02
        var tevTf = GuiActionRunner.execute(() -> p.state.dataset().transferFunction());
        List<ControlPoint> mine = List.of(new ControlPoint(0, new TFColor(0, 0, 0, 0)), new ControlPoint(2, new TFColor(0.2, 0.9, 0.3, 0.4)),
                new ControlPoint(6, new TFColor(1, 1, 1, 0.9)));
        GuiActionRunner.execute(() -> tevTf.setPoints(mine));
        fixture.comboBox("explore-field").selectItem("v02");
        GuiTestSupport.waitFor("v02", 60, () -> onEdt(() -> p.state.dataset().field().equals("v02")));
        assertNotEquals(mine, GuiActionRunner.execute(() -> p.state.dataset().transferFunction().points()));
        fixture.comboBox("explore-field").selectItem("tev");
        GuiTestSupport.waitFor("tev again", 60, () -> onEdt(() -> p.state.dataset().field().equals("tev")));
        assertSame(tevTf, GuiActionRunner.execute(() -> p.state.dataset().transferFunction()));
        assertEquals(mine, GuiActionRunner.execute(() -> p.state.dataset().transferFunction().points()));
        assertEquals(4, GuiActionRunner.execute(() -> p.state.dataset().step()), "the step stays when the field changes");
    }

    @Test
    void playingStepsThroughTheRunReadsAheadAndNeverBlocksTheEventThread() throws Exception {
        selectTab("Explore");
        Pane p = window.panes.get(0);
        GuiActionRunner.execute(() -> explore().speed.setValue(8.0));
        GuiTestSupport.click(fixture.toggleButton("explore-play"));
        Set<Integer> seen = new HashSet<>();
        boolean[] interactive = {false};
        AtomicLong worst = new AtomicLong();
        java.util.List<Long> latencies = java.util.Collections.synchronizedList(new java.util.ArrayList<>());
        boolean[] aheadCached = {false};
        long end = System.nanoTime() + 4_000_000_000L;
        while (System.nanoTime() < end) {
            long posted = System.nanoTime();
            SwingUtilities.invokeAndWait(() -> {
                long late = System.nanoTime() - posted;
                worst.accumulateAndGet(late, Math::max);
                latencies.add(late);
                Dataset d = p.state.dataset();
                seen.add(d.step());
                if (d.source() instanceof volvis.io.CachedDataset c && c.isCached(d.field(), (d.step() + 1) % d.source().steps())) {
                    aheadCached[0] = true;
                }
            });
            VolumeView.ShownFrame f = p.view.currentFrame();
            interactive[0] |= f != null && f.result().interactive();
            Thread.sleep(10);
        }
        assertTrue(seen.size() >= 3, "played through several steps: " + seen);
        // the status bar names the step being shown as it plays (it kept the step play started from)
        GuiTestSupport.waitFor("the status naming the step shown", 10, () -> onEdt(() -> {
            Dataset d = p.state.dataset();
            return d.step() != 0 && window.statusText().equals(d.label());
        }));
        assertTrue(aheadCached[0], "the next step was read ahead");
        assertTrue(interactive[0], "interactive frames while playing");
        java.util.List<Long> sorted = new java.util.ArrayList<>(latencies);
        java.util.Collections.sort(sorted);
        long p95 = sorted.get((int) (0.95 * (sorted.size() - 1)));
        System.out.println("event thread latency while playing: 95th percentile " + p95 / 1e6 + " ms, worst " + worst.get() / 1e6 + " ms");
        // every step is read, derived and swapped in while these probes run: a step read or derived on the
        // event thread would delay most of them; one late probe is the scheduler of a busy 2-core machine
        // (the event thread paints each frame through software OpenGL), so the bound is on the 95th percentile
        assertTrue(p95 < 100_000_000L, "event thread latency while playing: 95th percentile " + p95 / 1e6 + " ms");
        assertTrue(worst.get() < 1_000_000_000L, "event thread latency while playing: worst " + worst.get() / 1e6 + " ms");
        GuiTestSupport.click(fixture.toggleButton("explore-play"));
        assertFalse(GuiActionRunner.execute(() -> window.isPlaying()));
        assertFalse(awaitFull(p).interactive(), "the full frame when it stops");
    }

    @Test
    void playingFasterThanFramesComeShowsEveryStepBeforeTheNext() throws Exception {
        selectTab("Explore");
        Pane p = window.panes.get(0);
        // frames far slower than the steps asked for: a budget of a second, a step of a twentieth of a voxel
        GuiActionRunner.execute(() -> {
            p.state.setFrameBudgetMillis(1000);
            p.state.setSettings(p.state.settings().toBuilder().step(0.05).build());
            explore().speed.setValue(60.0);
        });
        awaitFull(p);
        java.util.List<String> unseen = java.util.Collections.synchronizedList(new java.util.ArrayList<>());
        Set<Integer> steps = java.util.Collections.synchronizedSet(new HashSet<>());
        // the volumes of the frames shown, as the window hears of them (its status bar's timing)
        Set<volvis.volume.Volume> shown = java.util.Collections.newSetFromMap(new java.util.IdentityHashMap<>());
        GuiActionRunner.execute(() -> {
            java.util.function.Consumer<RenderController.Stats> window = p.controller.statsListener();
            p.controller.setStatsListener(st -> {
                if (st != null) {
                    shown.add(st.volume());
                }
                window.accept(st);
            });
        });
        volvis.volume.Volume[] last = {GuiActionRunner.execute(() -> p.state.dataset().volume())};
        shown.add(last[0]);
        int[] lastStep = {GuiActionRunner.execute(() -> p.state.dataset().step())};
        GuiActionRunner.execute(() -> p.state.addListener(c -> {
            if (c != ViewerState.Change.DATASET) {
                return;
            }
            // the step being replaced was shown first
            if (!shown.contains(last[0])) {
                unseen.add("step " + lastStep[0]);
            }
            last[0] = p.state.dataset().volume();
            lastStep[0] = p.state.dataset().step();
            steps.add(lastStep[0]);
        }));
        GuiTestSupport.click(fixture.toggleButton("explore-play"));
        GuiTestSupport.waitFor("several steps played", 120, () -> steps.size() >= 3);
        GuiTestSupport.click(fixture.toggleButton("explore-play"));
        assertTrue(unseen.isEmpty(), "steps replaced before a frame of them was shown: " + unseen);
        // and the Explore tab names the step on screen once it stops
        awaitFull(p);
        int shownStep = GuiActionRunner.execute(() -> p.state.dataset().step());
        fixture.label("explore-time-label").requireText(java.util.regex.Pattern.compile("step " + shownStep + " of 5.*"));
    }

    private ExplorePanel explore() {
        return window.explorePanel;
    }

    /** Opens {@code file} into pane {@code p} as a user does: a click selects the pane, and the load opens into it. */
    private void openInto(Pane p, Path file) {
        GuiTestSupport.clickAt(robot, p.view, new Point(20, 20));
        assertSame(p, GuiActionRunner.execute(() -> window.selectedPane()));
        GuiActionRunner.execute(() -> window.load(file));
        GuiTestSupport.waitFor(file.getFileName() + " in its pane", 60, () -> onEdt(() -> file.equals(p.state.dataset().file())));
    }

    /** The Explore tab's 1 x 2 layout, chosen as the user chooses it, once both panes are there. */
    private void sideBySide() {
        selectTab("Explore");
        fixture.comboBox("compare-layout").selectItem("1 x 2");
        GuiTestSupport.waitFor("two panes", 30, () -> onEdt(() -> window.panes.size() == 2));
    }

    /** {@link #sideBySide} with {@code file} opened into the right pane, both panes at full quality: {left, right}. */
    private List<Pane> sideBySideWithOnTheRight(Path file) {
        sideBySide();
        Pane left = window.panes.get(0);
        Pane right = window.panes.get(1);
        openInto(right, file);
        awaitFull(left);
        awaitFull(right);
        return List.of(left, right);
    }

    @Test
    void twoRunsSideBySideShareTheCameraWhenLinkedAndNotWhenUnlinked() throws Exception {
        // the other run in the right pane
        List<Pane> both = sideBySideWithOnTheRight(TestData.dataset("series/impact-b.pvd"));
        Pane left = both.get(0);
        Pane right = both.get(1);
        assertEquals(TestData.dataset("series/impact-a.pvd"), GuiActionRunner.execute(() -> left.state.dataset().file()));
        assertTrue(right.view.label().startsWith("impact-b.pvd") && left.view.label().startsWith("impact-a.pvd"),
                left.view.label() + " | " + right.view.label());

        drag(left);
        awaitFull(left);
        awaitFull(right);
        assertArrayEquals(left.view.currentFrame().modelview(), right.view.currentFrame().modelview(), "linked: both turned");
        screenshot("compare-linked");

        fixture.checkBox("compare-link-cameras").uncheck();
        double[] before = GuiActionRunner.execute(() -> right.view.camera().modelview());
        drag(left);
        awaitFull(left);
        awaitFull(right);
        assertFalse(java.util.Arrays.equals(left.view.currentFrame().modelview(), right.view.currentFrame().modelview()), "unlinked");
        assertArrayEquals(before, GuiActionRunner.execute(() -> right.view.camera().modelview()), "the other pane stayed");

        Path png = tmp.resolve("comparison.png");
        GuiActionRunner.execute(() -> window.saveComparison(png)).get(60, java.util.concurrent.TimeUnit.SECONDS);
        BufferedImage img = ImageIO.read(png.toFile());
        java.nio.file.Files.copy(png, TestData.output("screenshots").resolve("saved-comparison.png"), java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        RenderResult l = left.view.currentFrame().result();
        RenderResult rr = right.view.currentFrame().result();
        assertEquals(l.width() + ImageSaver.PANE_GAP + rr.width(), img.getWidth(), "two panes side by side, a gap between");
        assertEquals(l.height(), img.getHeight());
        int centre = l.width() * (l.height() / 2) + l.width() / 2;
        assertEquals(l.argb()[centre] | 0xFF000000, img.getRGB(l.width() / 2, l.height() / 2) | 0xFF000000, "the left pane's frame");
        for (int gx = l.width(); gx < l.width() + ImageSaver.PANE_GAP; gx++) {
            assertEquals(ImageSaver.PANE_GAP_RGB, img.getRGB(gx, l.height() / 2) & 0xFFFFFF, "the gap at x = " + gx);
        }
        int rightCentre = rr.width() * (rr.height() / 2) + rr.width() / 2;
        assertEquals(rr.argb()[rightCentre] | 0xFF000000,
                img.getRGB(l.width() + ImageSaver.PANE_GAP + rr.width() / 2, rr.height() / 2) | 0xFF000000, "the right pane's frame, past the gap");

        // saved in the same event-thread turn as an edit that makes the left pane empty: the file has the edit, not the
        // frame still on screen (found by review)
        assertTrue((l.argb()[centre] & 0xFFFFFF) != 0, "something shows at the left pane's centre");
        Path edited = tmp.resolve("edited.png");
        GuiActionRunner.execute(() -> {
            var tf = left.state.dataset().transferFunction();
            tf.setPoints(tf.points().stream().map(q -> new ControlPoint(q.value(), q.color().withAlpha(0))).toList());
            return window.saveComparison(edited);
        }).get(60, java.util.concurrent.TimeUnit.SECONDS);
        BufferedImage e = ImageIO.read(edited.toFile());
        assertEquals(0, e.getRGB(l.width() / 2, l.height() / 2) & 0xFFFFFF, "the left pane as edited: nothing shows");
    }

    @Test
    void aSavedGridOfFourPanesHasGapsAcrossAndDown() throws Exception {
        selectTab("Explore");
        fixture.comboBox("compare-layout").selectItem("2 x 2");
        GuiTestSupport.waitFor("four panes", 30, () -> onEdt(() -> window.panes.size() == 4));
        RenderResult[] shown = new RenderResult[4];
        for (int i = 0; i < 4; i++) {
            shown[i] = awaitFull(window.panes.get(i));
        }
        Path png = tmp.resolve("grid.png");
        GuiActionRunner.execute(() -> window.saveComparison(png)).get(60, java.util.concurrent.TimeUnit.SECONDS);
        BufferedImage img = ImageIO.read(png.toFile());
        int w = 0;
        int h = 0;
        for (RenderResult r : shown) {
            w = Math.max(w, r.width());
            h = Math.max(h, r.height());
        }
        int gap = ImageSaver.PANE_GAP;
        assertEquals(2 * w + gap, img.getWidth());
        assertEquals(2 * h + gap, img.getHeight());
        for (int d = 0; d < gap; d++) {
            assertEquals(ImageSaver.PANE_GAP_RGB, img.getRGB(w + d, h / 2) & 0xFFFFFF, "the gap across, upper row");
            assertEquals(ImageSaver.PANE_GAP_RGB, img.getRGB(w / 2, h + d) & 0xFFFFFF, "the gap down, left column");
        }
        // each pane's centre pixel, past the gaps before it
        for (int i = 0; i < 4; i++) {
            RenderResult r = shown[i];
            int x = (i % 2) * (w + gap) + r.width() / 2;
            int y = (i / 2) * (h + gap) + r.height() / 2;
            assertEquals(r.argb()[r.width() * (r.height() / 2) + r.width() / 2] | 0xFF000000, img.getRGB(x, y) | 0xFF000000, "pane " + i);
        }
    }

    /** Undo and Redo show the selected pane's own history: none for a pane that shows nothing yet. */
    @Test
    void undoFollowsTheSelectedPane() {
        selectTab("Transfer function");
        Pane left = window.panes.get(0);
        GuiActionRunner.execute(() -> left.state.dataset().transferFunction().add(
                new volvis.tf.ControlPoint(left.state.dataset().volume().max() / 2, new volvis.tf.TFColor(1, 1, 1, 0.5))));
        fixture.button("tf-undo").requireEnabled();
        // the window's panels follow the selected pane's state; a pane with nothing in it yet says only its settings
        GuiActionRunner.execute(() -> window.state.select(new ViewerState()));
        robot.waitForIdle();
        fixture.button("tf-undo").requireDisabled();
        fixture.button("tf-redo").requireDisabled();
        GuiActionRunner.execute(() -> window.state.select(left.state));
        robot.waitForIdle();
        fixture.button("tf-undo").requireEnabled();
    }

    @Test
    void linkedTimeStepsFollowTheSelectedPane() throws Exception {
        sideBySide();
        // View > Compare marks the layout shown, whichever control chose it
        fixture.menuItemWithPath("View", "Compare").click();
        assertTrue(GuiActionRunner.execute(() -> fixture.menuItemWithPath("View", "Compare", "Side by side (1 x 2)").target().isSelected()));
        assertFalse(GuiActionRunner.execute(() -> fixture.menuItemWithPath("View", "Compare", "Single view").target().isSelected()));
        robot.pressAndReleaseKeys(java.awt.event.KeyEvent.VK_ESCAPE, java.awt.event.KeyEvent.VK_ESCAPE);
        Pane right = window.panes.get(1);
        fixture.comboBox("compare-link-time").selectItem("by step");
        fixture.slider("explore-time").slideTo(3);
        GuiTestSupport.waitFor("the right pane at step 3", 60, () -> onEdt(() -> right.state.dataset().step() == 3));

        fixture.comboBox("compare-link-time").selectItem("independent");
        fixture.slider("explore-time").slideTo(1);
        GuiTestSupport.waitFor("the left pane at step 1", 60, () -> onEdt(() -> window.panes.get(0).state.dataset().step() == 1));
        Thread.sleep(300);
        assertEquals(3, GuiActionRunner.execute(() -> right.state.dataset().step()), "unlinked: the right pane stays");

        // linked again, and another run opened into the right pane: it opens at the left pane's step, not at its first
        fixture.comboBox("compare-link-time").selectItem("by step");
        GuiTestSupport.waitFor("the right pane back at step 1", 60, () -> onEdt(() -> right.state.dataset().step() == 1));
        Path other = TestData.dataset("series/impact-b.pvd");
        openInto(right, other);
        GuiTestSupport.waitFor("the other run at the linked step", 60, () -> onEdt(() -> other.equals(right.state.dataset().file())
                && right.state.dataset().step() == 1));
        assertEquals(1, GuiActionRunner.execute(() -> window.panes.get(0).state.dataset().step()), "the left pane stays at its step");
    }

    @Test
    void linkedPanesOfFilesOfDifferentSizesEachFrameTheirOwnVolume() throws Exception {
        // the brain (about 200 units) beside the asteroid run (millions): the shared camera was fitted to the last file
        // opened, so the other pane saw its volume from inside or as a dot, and Reset view could not mend it
        List<Pane> both = sideBySideWithOnTheRight(TestData.dataset("fld/mni-t1.fld"));
        Pane left = both.get(0);
        Pane right = both.get(1);
        assertTrue(GuiActionRunner.execute(() -> left.view.camera().linkedWith(right.view.camera())), "linked");
        for (Pane p : List.of(left, right)) {
            double[] own = GuiActionRunner.execute(() -> {
                ViewCamera c = new ViewCamera();
                c.reset(p.state.dataset().volume());
                return c.modelview();
            });
            assertArrayEquals(own, GuiActionRunner.execute(() -> p.view.camera().modelview()), 1e-9 * Math.abs(own[14]),
                    p.state.dataset().file() + " framed on its own volume");
        }
        // a turn of one turns both (the same rotation), each about its own centre
        drag(left);
        awaitFull(left);
        awaitFull(right);
        screenshot("compare-different-sizes");
        double[] l = GuiActionRunner.execute(() -> left.view.camera().modelview());
        double[] r = GuiActionRunner.execute(() -> right.view.camera().modelview());
        for (int k : new int[] {0, 1, 2, 4, 5, 6, 8, 9, 10}) {
            assertEquals(l[k], r[k], 1e-12, "the rotation's entry " + k);
        }
        assertFalse(java.util.Arrays.equals(l, r), "each about its own centre");
        // unlinked: the other pane stays where it was; reset, the left pane frames its own volume again
        double[] rightBefore = GuiActionRunner.execute(() -> right.view.camera().modelview());
        fixture.checkBox("compare-link-cameras").uncheck();
        assertArrayEquals(rightBefore, GuiActionRunner.execute(() -> right.view.camera().modelview()), 1e-9 * Math.abs(rightBefore[14]));
        GuiTestSupport.clickAt(robot, left.view, new Point(20, 20));
        GuiActionRunner.execute(() -> window.resetView());
        for (Pane p : List.of(left)) {
            double[] own = ownReset(p);
            assertArrayEquals(own, GuiActionRunner.execute(() -> p.view.camera().modelview()), 1e-9 * Math.abs(own[14]));
        }
        // linked again, and reset: each pane at its own volume's reset view (relinking handed out the selected one's frame)
        fixture.checkBox("compare-link-cameras").check();
        GuiActionRunner.execute(() -> window.resetView());
        for (Pane p : List.of(left, right)) {
            double[] own = ownReset(p);
            assertArrayEquals(own, GuiActionRunner.execute(() -> p.view.camera().modelview()), 1e-9 * Math.abs(own[14]),
                    p.state.dataset().file() + " relinked");
        }
    }

    /** The modelview of the reset view of what pane {@code p} shows. */
    private static double[] ownReset(Pane p) {
        return GuiActionRunner.execute(() -> {
            ViewCamera c = new ViewCamera();
            c.reset(p.state.dataset().volume());
            return c.modelview();
        });
    }

    @Test
    void theStatusBarNamesTheSelectedPaneNotOneThatFollowedIt() throws Exception {
        sideBySide();
        Pane left = window.panes.get(0);
        Pane right = window.panes.get(1);
        // the right pane shows tev, the left prs; the right follows the left's steps
        GuiTestSupport.clickAt(robot, right.view, new Point(20, 20));
        fixture.comboBox("explore-field").selectItem("tev");
        GuiTestSupport.waitFor("tev on the right", 60, () -> onEdt(() -> right.state.dataset().field().equals("tev")));
        awaitFull(right);
        GuiTestSupport.clickAt(robot, left.view, new Point(20, 20));
        assertEquals(GuiActionRunner.execute(() -> left.state.dataset().label()), GuiActionRunner.execute(() -> window.statusText()),
                "selecting a pane names it");
        fixture.comboBox("compare-link-time").selectItem("by step");
        for (int step : new int[] {3, 1, 4}) {
            fixture.slider("explore-time").slideTo(step);
            GuiTestSupport.waitFor("both panes at step " + step, 60,
                    () -> onEdt(() -> left.state.dataset().step() == step && right.state.dataset().step() == step));
            awaitFull(left);
            awaitFull(right);
            String shown = GuiActionRunner.execute(() -> window.statusText());
            assertEquals(GuiActionRunner.execute(() -> left.state.dataset().label()), shown, "the selected pane at step " + step);
            assertTrue(shown.contains("prs"), shown);
        }
        GuiTestSupport.clickAt(robot, right.view, new Point(20, 20));
        assertEquals(GuiActionRunner.execute(() -> right.state.dataset().label()), GuiActionRunner.execute(() -> window.statusText()));
    }

    /**
     * A source that reads as {@code of} does, counting the reads of each step, except that a read of a step {@code holds}
     * takes waits until {@link #release} (or its thread's interruption): what a slow disk or a large step does to the
     * window's background reads.
     */
    private static final class HeldSource implements volvis.io.Dataset {
        private final volvis.io.Dataset of;
        private final java.util.function.IntPredicate holds;
        private final java.util.concurrent.ConcurrentHashMap<Integer, java.util.concurrent.atomic.AtomicInteger> reads =
                new java.util.concurrent.ConcurrentHashMap<>();
        final java.util.concurrent.CountDownLatch entered = new java.util.concurrent.CountDownLatch(1);
        private final java.util.concurrent.CountDownLatch release = new java.util.concurrent.CountDownLatch(1);

        /** Holding every step after the first. */
        HeldSource(volvis.io.Dataset of) {
            this(of, step -> step > 0);
        }

        HeldSource(volvis.io.Dataset of, java.util.function.IntPredicate holds) {
            this.of = of;
            this.holds = holds;
        }

        void release() {
            release.countDown();
        }

        int reads(int step) {
            var n = reads.get(step);
            return n == null ? 0 : n.get();
        }

        @Override
        public Path file() {
            return of.file();
        }

        @Override
        public String format() {
            return of.format();
        }

        @Override
        public volvis.volume.Grid grid() {
            return of.grid();
        }

        @Override
        public List<volvis.io.FieldInfo> fields() {
            return of.fields();
        }

        @Override
        public double[] times() {
            return of.times();
        }

        @Override
        public volvis.volume.Volume read(String field, int step, volvis.io.LoadProgress progress) throws java.io.IOException {
            reads.computeIfAbsent(step, k -> new java.util.concurrent.atomic.AtomicInteger()).incrementAndGet();
            if (holds.test(step)) {
                entered.countDown();
                try {
                    release.await();
                } catch (InterruptedException e) {
                    throw new java.io.InterruptedIOException("cancelled");
                }
            }
            return of.read(field, step, progress);
        }
    }

    @Test
    void aReadAheadQueuedForAFileNoLongerShownIsNotRead() throws Exception {
        Pane p = window.panes.get(0);
        HeldSource counting = new HeldSource(GuiActionRunner.execute(() -> p.state.dataset().source()), step -> step == 2);
        Dataset d0 = DatasetLoader.forStep(counting, "tev", 0, null, null, null, false, f -> { });
        GuiActionRunner.execute(() -> p.state.setDataset(d0));
        // step 1 shown: its read-ahead of step 2 is held, which keeps the read-ahead thread busy
        GuiActionRunner.execute(() -> window.showFieldStep(p, "tev", 1));
        assertTrue(counting.entered.await(30, java.util.concurrent.TimeUnit.SECONDS), "step 2 read ahead");
        // step 3 shown: its read-ahead of step 4 waits behind
        GuiActionRunner.execute(() -> window.showFieldStep(p, "tev", 3));
        GuiTestSupport.waitFor("step 3", 60, () -> onEdt(() -> p.state.dataset().step() == 3));
        Path other = TestData.dataset("fld/neghip.fld");
        GuiActionRunner.execute(() -> window.load(other));
        GuiTestSupport.waitFor("neghip", 60, () -> onEdt(() -> other.equals(p.state.dataset().file())));
        counting.release();
        // the queued read-ahead runs next on its thread and must find the run no longer shown; a task queued behind it
        // tells when it has had its turn
        GuiActionRunner.execute(() -> window.readAheadsDone()).get(30, java.util.concurrent.TimeUnit.SECONDS);
        assertEquals(1, counting.reads(2), "step 2 was read ahead");
        assertEquals(0, counting.reads(4), "the run's step 4 is not read once no pane shows the run");
    }

    /** Pane {@code p} shows step 0 of {@code held}'s field tev, as the window shows a step it read. */
    private void show(Pane p, HeldSource held) throws Exception {
        Dataset d0 = DatasetLoader.forStep(held, "tev", 0, null, null, null, false, f -> { });
        GuiActionRunner.execute(() -> p.state.setDataset(d0));
        awaitFull(p);
    }

    /** Waits until {@code w} is done and the event thread has run what it queued (its done()). */
    private void awaitDone(javax.swing.SwingWorker<?, ?> w) throws Exception {
        GuiTestSupport.waitFor("the background read to end", 60, w::isDone);
        SwingUtilities.invokeAndWait(() -> { });
        SwingUtilities.invokeAndWait(() -> { });
        robot.waitForIdle();
    }

    @Test
    void aStepStillBeingReadWhenAnotherFileOpensNeverReplacesIt() throws Exception {
        Pane p = window.panes.get(0);
        HeldSource held = new HeldSource(GuiActionRunner.execute(() -> p.state.dataset().source()));
        show(p, held);
        javax.swing.SwingWorker<?, ?> step = GuiActionRunner.execute(() -> {
            window.showFieldStep(p, "tev", 2);
            return p.stepLoading;
        });
        assertTrue(held.entered.await(30, java.util.concurrent.TimeUnit.SECONDS), "the step's read started");
        Path other = TestData.dataset("fld/neghip.fld");
        GuiActionRunner.execute(() -> window.load(other));
        GuiTestSupport.waitFor("neghip", 60, () -> onEdt(() -> other.equals(p.state.dataset().file())));
        // the step's read ends (as a slow one would, after the new file is shown) or was stopped
        held.release();
        awaitDone(step);
        assertEquals(other, GuiActionRunner.execute(() -> p.state.dataset().file()), "the file opened last stays shown");
        assertEquals(other.getFileName() + " — VolVis", GuiActionRunner.execute(() -> window.getTitle()));
    }

    @Test
    void aHistogramOverAllStepsOfAFileNoLongerShownIsNotKeptForTheNextOne() throws Exception {
        selectTab("Explore");
        Pane p = window.panes.get(0);
        HeldSource held = new HeldSource(GuiActionRunner.execute(() -> p.state.dataset().source()));
        show(p, held);
        fixture.comboBox("explore-scope").selectItem("all steps");
        assertTrue(held.entered.await(30, java.util.concurrent.TimeUnit.SECONDS), "every step's read started");
        javax.swing.SwingWorker<?, ?> reading = GuiActionRunner.execute(() -> p.histogramLoading);
        // another run with the same fields opens in the pane before run a's steps are all read
        Path b = TestData.dataset("series/impact-b.pvd");
        GuiActionRunner.execute(() -> window.load(b));
        GuiTestSupport.waitFor("run b", 60, () -> onEdt(() -> b.equals(p.state.dataset().file())));
        held.release();
        awaitDone(reading);
        assertEquals(null, GuiActionRunner.execute(() -> p.overSteps("tev")), "run a's histogram is not kept as run b's");
        assertEquals(null, GuiActionRunner.execute(() -> p.histogramLoading));
        Dataset shown = GuiActionRunner.execute(() -> p.state.dataset());
        assertSame(shown.volume().histogram(), shown.histogram(), "run b shows its own step's histogram");
        // and the scope box and the stepping agree on it: "this step" shown, and a step does not read every step again
        assertEquals("this step", GuiActionRunner.execute(() -> window.explorePanel.scope.getSelectedItem()));
        fixture.slider("explore-time").slideTo(1);
        GuiTestSupport.waitFor("run b at step 1", 60, () -> onEdt(() -> p.state.dataset().step() == 1));
        Thread.sleep(300);
        assertEquals(null, GuiActionRunner.execute(() -> p.histogramLoading), "no read of every step");
        assertEquals("this step", GuiActionRunner.execute(() -> window.explorePanel.scope.getSelectedItem()));
        Dataset stepped = GuiActionRunner.execute(() -> p.state.dataset());
        assertSame(stepped.volume().histogram(), stepped.histogram(), "the step's own histogram");
    }

    @Test
    void stoppingPlayAfterSelectingAnotherPaneEndsThePlayedPanesInteractiveFrames() throws Exception {
        sideBySide();
        Pane left = window.panes.get(0);
        Pane right = window.panes.get(1);
        GuiActionRunner.execute(() -> {
            window.select(left);
            window.setPlaying(true);
        });
        assertTrue(GuiActionRunner.execute(() -> left.state.isAdjusting()), "the played pane draws interactive frames");
        // the time link is off: only the left pane plays; the user clicks the right one, then stops
        GuiActionRunner.execute(() -> {
            window.select(right);
            window.setPlaying(false);
        });
        assertFalse(GuiActionRunner.execute(() -> left.state.isAdjusting()), "the played pane is no longer adjusting");
        assertFalse(GuiActionRunner.execute(() -> right.state.isAdjusting()));
        assertFalse(awaitFull(left).interactive(), "the played pane ends at full quality");
    }

    /**
     * Linked panes of files in other frames (the run beside a head in RAS) in the slicer's axial plane each face their own
     * plane, after the second file opens and after Reset view in either (one of them was seen edge on).
     */
    @Test
    void linkedPanesOfFilesInOtherFramesEachFaceTheirOwnSlicerPlane() throws Exception {
        GuiActionRunner.execute(() -> window.setMode(volvis.render.RenderMode.SLICER));
        GuiActionRunner.execute(() -> window.state.setSettings(window.state.settings().toBuilder()
                .slice(new volvis.render.Slice(volvis.render.Slice.Axis.Z, 0.5)).build()));
        sideBySide();
        Pane left = window.panes.get(0);
        Pane right = window.panes.get(1);
        openInto(right, TestData.dataset("nifti/mni-t1.nii.gz"));
        awaitFull(right);
        assertFacesItsAxialPlane(left, "the run, after the head opened beside it");
        assertFacesItsAxialPlane(right, "the head");
        for (Pane p : List.of(right, left)) {
            GuiActionRunner.execute(() -> {
                window.select(p);
                window.resetView();
            });
            assertFacesItsAxialPlane(left, "the run, after Reset view in the " + (p == left ? "left" : "right") + " pane");
            assertFacesItsAxialPlane(right, "the head, after Reset view in the " + (p == left ? "left" : "right") + " pane");
        }
        // unlinked and linked again, from either pane: each still faces its own
        for (Pane p : List.of(right, left)) {
            GuiActionRunner.execute(() -> {
                window.select(p);
                window.setLinkCameras(false);
                window.setLinkCameras(true);
            });
            assertFacesItsAxialPlane(left, "the run, relinked from the " + (p == left ? "left" : "right") + " pane");
            assertFacesItsAxialPlane(right, "the head, relinked from the " + (p == left ? "left" : "right") + " pane");
        }
        // two more panes: they show the selected pane's file, facing its plane too
        GuiActionRunner.execute(() -> window.setPaneCount(4));
        for (Pane p : GuiActionRunner.execute(() -> List.copyOf(window.panes))) {
            assertFacesItsAxialPlane(p, "pane " + window.panes.indexOf(p) + " of four");
        }
    }

    /** The pane's view looks along its volume's z axis (its axial plane face on). */
    private void assertFacesItsAxialPlane(Pane p, String what) {
        double[] m = GuiActionRunner.execute(() -> p.view.camera().modelview());
        double[] n = GuiActionRunner.execute(() -> volvis.render.Slice.Axis.Z.worldDirection(p.state.dataset().volume()));
        // the view's back axis (the modelview's third row) along the plane's normal
        double cos = (m[2] * n[0] + m[6] * n[1] + m[10] * n[2]) / Math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        assertEquals(1, Math.abs(cos), 1e-9, what + " faces its axial plane");
    }

    /** Selecting another pane while a run plays (time unlinked) leaves the playing to the pane it started in. */
    @Test
    void selectingAnotherPaneWhileARunPlaysKeepsThePlayInThePaneItStartedIn() throws Exception {
        sideBySide();
        Pane left = window.panes.get(0);
        Pane right = window.panes.get(1);
        GuiActionRunner.execute(() -> {
            explore().speed.setValue(20.0);
            window.select(left);
            window.setPlaying(true);
            window.select(right);
        });
        int rightStep = GuiActionRunner.execute(() -> right.state.dataset().step());
        Set<Integer> leftSteps = java.util.Collections.synchronizedSet(new HashSet<>());
        GuiActionRunner.execute(() -> left.state.addListener(c -> {
            if (c == ViewerState.Change.DATASET) {
                leftSteps.add(left.state.dataset().step());
            }
        }));
        GuiTestSupport.waitFor("the left pane playing on", 60, () -> leftSteps.size() >= 3);
        GuiActionRunner.execute(() -> window.setPlaying(false));
        assertEquals(rightStep, GuiActionRunner.execute(() -> right.state.dataset().step()), "the pane selected later did not play");
        assertFalse(awaitFull(left).interactive(), "the played pane ends at full quality");
        assertFalse(GuiActionRunner.execute(() -> right.state.isAdjusting()));
    }

    /**
     * A file of one step opened into a pane while its run plays (Play pressed during the load) stops the playing: the
     * pane ends at full quality, and Play is off, not stuck on Pause.
     */
    @Test
    void aFileOpenedIntoAPlayingPaneStopsThePlay() throws Exception {
        Pane p = window.panes.get(0);
        GuiActionRunner.execute(() -> window.setPlaying(true));
        assertTrue(GuiActionRunner.execute(() -> window.isPlaying()));
        Path one = TestData.dataset("fld/mri-head.fld");
        GuiActionRunner.execute(() -> {
            window.load(one);
            // Play again while it loads: the run still shows, so the button is there to press
            window.setPlaying(true);
        });
        GuiTestSupport.waitFor("the file", 120, () -> onEdt(() -> one.equals(p.state.dataset().file())));
        GuiTestSupport.waitFor("play stopped", 30, () -> onEdt(() -> !window.isPlaying()));
        assertFalse(awaitFull(p).interactive(), "full quality once it stopped");
        assertFalse(GuiActionRunner.execute(() -> p.state.isAdjusting()));
        assertFalse(GuiActionRunner.execute(() -> explore().play.isSelected()), "Play is off");
    }

    /**
     * A step left behind is not kept alive: with shading, step 0's gradient can be collected once step 2 is shown (the
     * finished load that opened the run held step 0 whole, and each finished step read held its step).
     */
    @Test
    void aStepLeftBehindLetsItsGradientGo() throws Exception {
        Pane p = window.panes.get(0);
        GuiActionRunner.execute(() -> p.state.setSettings(p.state.settings().toBuilder().shading(true).build()));
        GuiTestSupport.waitFor("step 0's gradient", 120, () -> onEdt(() -> p.state.dataset().gradient() != null));
        awaitFull(p);
        java.lang.ref.WeakReference<Object> gradient0 = new java.lang.ref.WeakReference<>(GuiActionRunner.execute(() -> p.state.dataset().gradient()));
        for (int step : new int[] {1, 2}) {
            GuiActionRunner.execute(() -> window.showFieldStep(p, p.state.dataset().field(), step));
            GuiTestSupport.waitFor("step " + step, 60, () -> onEdt(() -> p.state.dataset().step() == step && p.state.dataset().gradient() != null));
            awaitFull(p);
        }
        for (int i = 0; i < 20 && gradient0.get() != null; i++) {
            System.gc();
            Thread.sleep(50);
        }
        assertTrue(gradient0.get() == null, "step 0's gradient is still reachable while step 2 is shown");
    }

    /** A pane closed asks for no frames and shows none: a frame of it still rendering brings no refinement nobody sees. */
    @Test
    void aClosedPaneRendersNoMoreFrames() throws Exception {
        sideBySide();
        Pane right = window.panes.get(1);
        awaitFull(right);
        VolumeView.ShownFrame last = right.view.currentFrame();
        GuiActionRunner.execute(() -> {
            // an interactive frame asked for just before the pane goes, as a drag's last would be
            right.controller.requestFrame(true);
            window.setPaneCount(1);
            right.controller.requestFrame(false);
        });
        Thread.sleep(1500);
        assertTrue(onEdt(() -> right.controller.framesIdle()), "nothing waits or renders for the closed pane");
        assertSame(last, right.view.currentFrame(), "no frame was shown in the closed pane");
    }

    @Test
    void aSliceSetWhilePlayingDoesNotEndThePlaysInteractiveFrames() throws Exception {
        Pane p = window.panes.get(0);
        GuiActionRunner.execute(() -> window.setPlaying(true));
        assertTrue(GuiActionRunner.execute(() -> p.state.isAdjusting()));
        // a value set without a drag (a key, a click on the track) while the steps play
        GuiActionRunner.execute(() -> window.raycasterPanel.slicePosition.setValue(300));
        assertTrue(GuiActionRunner.execute(() -> p.state.isAdjusting()), "still playing: still interactive");
        GuiActionRunner.execute(() -> window.setPlaying(false));
        assertFalse(GuiActionRunner.execute(() -> p.state.isAdjusting()));
    }

    @Test
    void aPaneTakenAwayIsShutDownAndAFileLoadingForItOpensInTheOneLeft() throws Exception {
        sideBySide();
        Pane left = window.panes.get(0);
        Pane right = window.panes.get(1);
        awaitFull(right);
        GuiActionRunner.execute(() -> window.setLinkTransferFunctions(true));
        var shared = GuiActionRunner.execute(() -> right.state.dataset().transferFunction());
        assertSame(shared, GuiActionRunner.execute(() -> left.state.dataset().transferFunction()), "linked: one function");
        // a file opened into the right pane, which goes before the file is read
        Path brain = TestData.dataset("fld/mni-t1.fld");
        GuiActionRunner.execute(() -> {
            window.select(right);
            window.load(brain);
            window.setPaneCount(1);
        });
        GuiTestSupport.waitFor("the brain in the pane left", 60, () -> onEdt(() -> brain.equals(left.state.dataset().file())));
        // a frame it was rendering when it went may still end; then nothing more: an edit of the function it shared asks
        // the pane that is gone for no frame (checked in the same event-thread turn as the edit, before any could end)
        GuiTestSupport.waitFor("the pane that is gone to render nothing", 60, () -> onEdt(() -> right.controller.framesIdle()));
        assertTrue(GuiActionRunner.execute(() -> {
            shared.set(0, new ControlPoint(shared.point(0).value(), new TFColor(0.5, 0.5, 0.5, 0)));
            return right.controller.framesIdle();
        }), "an edit asks the pane that is gone for no frame");
    }

    @Test
    void theEditorsKeepTheirSelectionAndZoomWhenTheStepChanges() throws Exception {
        Pane p = window.panes.get(0);
        TransferFunctionView one = window.tfPanel.view;
        TransferFunction2DView two = window.tf2dPanel.view;
        GuiActionRunner.execute(() -> {
            var tf2 = p.state.dataset().transferFunction2D();
            tf2.add(new volvis.tf.TriangleWidget(1, 0.5, 0.5, 1, 0, 0));
            tf2.add(new volvis.tf.TriangleWidget(2, 0.5, 0.5, 0, 1, 0));
            one.select(1);
            two.select(1);
            one.setOpacityMax(TransferFunctionView.OPACITY_ZOOMS[TransferFunctionView.OPACITY_ZOOMS.length - 1]);
            return null;
        });
        double zoom = GuiActionRunner.execute(() -> one.opacityMax());
        GuiActionRunner.execute(() -> window.showFieldStep(p, p.state.dataset().field(), 3));
        GuiTestSupport.waitFor("step 3", 60, () -> onEdt(() -> p.state.dataset().step() == 3));
        awaitFull(p);
        assertEquals(1, GuiActionRunner.execute(() -> one.selected()), "the 1D editor's point stays selected");
        assertEquals(1, GuiActionRunner.execute(() -> two.selected()), "the 2D editor's widget stays selected");
        assertEquals(zoom, GuiActionRunner.execute(() -> one.opacityMax()), "the opacity axis keeps its zoom");
    }

    @Test
    void aNewSpeedTakesEffectWhileTheStepsPlay() {
        GuiActionRunner.execute(() -> window.setPlaying(true));
        assertEquals(250, GuiActionRunner.execute(() -> window.playerDelay()), "4 steps a second");
        GuiActionRunner.execute(() -> window.explorePanel.speed.setValue(20.0));
        assertEquals(50, GuiActionRunner.execute(() -> window.playerDelay()), "20 steps a second, without a new Play");
        GuiActionRunner.execute(() -> window.setPlaying(false));
    }

    @Test
    void savingAPresetOverAFileAsksFirstAndNoChoosesAgain() throws Exception {
        Path existing = Files.writeString(tmp.resolve("mine.json"), "[]");
        java.util.concurrent.atomic.AtomicReference<Path> chosen = new java.util.concurrent.atomic.AtomicReference<>(Path.of("unset"));
        SwingUtilities.invokeLater(() -> chosen.set(JsonFileDialog.save(window, "Transfer-function presets", "head: bone/soft")));
        // the name without .json: the dialog adds it, and asks about the file it would write
        javax.swing.JFileChooser chooser = fixture.fileChooser(org.assertj.swing.timing.Timeout.timeout(20_000)).target();
        // a name is proposed, made fit for a file, in the folder the dialogs last used
        assertEquals("head_ bone_soft.json", GuiActionRunner.execute(() -> chooser.getSelectedFile().getName()));
        assertEquals(RecentFiles.forUser().lastFolder().getAbsoluteFile(), GuiActionRunner.execute(() -> chooser.getCurrentDirectory().getAbsoluteFile()));
        GuiActionRunner.execute(() -> {
            chooser.setSelectedFile(tmp.resolve("mine").toFile());
            chooser.approveSelection();
        });
        GuiTestSupport.answer(fixture, java.util.regex.Pattern.compile("mine\\.json exists\\. Replace it\\?"), false);
        // No: the dialog comes back; cancelling it saves nothing
        GuiTestSupport.waitFor("the dialog again", 20, () -> GuiActionRunner.execute(chooser::isShowing));
        GuiActionRunner.execute(chooser::cancelSelection);
        GuiTestSupport.waitFor("the dialog to return", 20, () -> !Path.of("unset").equals(chosen.get()));
        assertEquals(null, chosen.get());
        assertEquals("[]", Files.readString(existing), "the file is untouched");
    }

    /** A preset saved in a folder makes it where the next preset dialog (and the others) start. */
    @Test
    void aPresetSavedInAFolderIsWhereTheNextDialogStarts() throws Exception {
        Path folder = Files.createDirectories(tmp.resolve("presets"));
        java.util.concurrent.atomic.AtomicReference<Path> chosen = new java.util.concurrent.atomic.AtomicReference<>(Path.of("unset"));
        SwingUtilities.invokeLater(() -> chosen.set(JsonFileDialog.save(window, "Transfer-function presets", "p")));
        javax.swing.JFileChooser chooser = fixture.fileChooser(org.assertj.swing.timing.Timeout.timeout(20_000)).target();
        GuiActionRunner.execute(() -> {
            chooser.setSelectedFile(folder.resolve("mine").toFile());
            chooser.approveSelection();
        });
        GuiTestSupport.waitFor("the dialog to return", 20, () -> !Path.of("unset").equals(chosen.get()));
        assertEquals(folder.resolve("mine.json"), chosen.get());
        assertEquals(folder.toFile().getAbsoluteFile(), RecentFiles.forUser().lastFolder().getAbsoluteFile());
        java.util.concurrent.atomic.AtomicReference<Path> opened = new java.util.concurrent.atomic.AtomicReference<>(Path.of("unset"));
        SwingUtilities.invokeLater(() -> opened.set(JsonFileDialog.open(window, "Transfer-function presets")));
        javax.swing.JFileChooser next = fixture.fileChooser(org.assertj.swing.timing.Timeout.timeout(20_000)).target();
        assertEquals(folder.toFile().getAbsoluteFile(), GuiActionRunner.execute(() -> next.getCurrentDirectory().getAbsoluteFile()));
        GuiActionRunner.execute(next::cancelSelection);
        GuiTestSupport.waitFor("the open dialog to return", 20, () -> !Path.of("unset").equals(opened.get()));
        // what a save or a load did is said in the status bar (an earlier failure's message lingered there)
        Path saved = folder.resolve("x.json");
        GuiActionRunner.execute(() -> window.tfPanel.savePreset(saved));
        assertEquals("Saved the transfer function as " + saved, GuiActionRunner.execute(() -> window.statusText()));
        GuiActionRunner.execute(() -> window.tfPanel.loadPreset(saved));
        assertEquals("Loaded the preset x from x.json", GuiActionRunner.execute(() -> window.statusText()));
        Path widgets = folder.resolve("w.json");
        GuiActionRunner.execute(() -> window.tf2dPanel.save(widgets));
        assertEquals("Saved the 2D transfer function as " + widgets, GuiActionRunner.execute(() -> window.statusText()));
        int n = GuiActionRunner.execute(() -> window.state.dataset().transferFunction2D().size());
        GuiActionRunner.execute(() -> window.tf2dPanel.load(widgets));
        assertEquals("Loaded " + n + (n == 1 ? " widget" : " widgets") + " from w.json", GuiActionRunner.execute(() -> window.statusText()));
    }

    @Test
    void isosurfacesBelongToTheirFieldAndAnotherFileStartsFromItsOwn() {
        Pane p = window.panes.get(0);
        List<volvis.render.Isosurface> mine = List.of(volvis.render.Isosurface.at(0.123));
        String first = GuiActionRunner.execute(() -> p.state.dataset().field());
        GuiActionRunner.execute(() -> p.state.setSettings(p.state.settings().toBuilder().isosurfaces(mine).build()));
        GuiActionRunner.execute(() -> window.showFieldStep(p, "tev", p.state.dataset().step()));
        GuiTestSupport.waitFor("tev", 60, () -> onEdt(() -> p.state.dataset().field().equals("tev")));
        assertNotEquals("tev", first);
        assertEquals(List.of(), GuiActionRunner.execute(() -> p.state.settings().isosurfaces()), "tev starts from the data's default");
        GuiActionRunner.execute(() -> window.showFieldStep(p, first, p.state.dataset().step()));
        GuiTestSupport.waitFor(first, 60, () -> onEdt(() -> p.state.dataset().field().equals(first)));
        assertEquals(mine, GuiActionRunner.execute(() -> p.state.settings().isosurfaces()), first + " gets its surfaces back");
        // the same field's next step keeps them
        GuiActionRunner.execute(() -> window.showFieldStep(p, first, 2));
        GuiTestSupport.waitFor("step 2", 60, () -> onEdt(() -> p.state.dataset().step() == 2));
        assertEquals(mine, GuiActionRunner.execute(() -> p.state.settings().isosurfaces()), "another step, the same surfaces");
        Path other = TestData.dataset("fld/neghip.fld");
        GuiActionRunner.execute(() -> window.load(other));
        GuiTestSupport.waitFor("neghip", 60, () -> onEdt(() -> other.equals(p.state.dataset().file())));
        assertEquals(List.of(), GuiActionRunner.execute(() -> p.state.settings().isosurfaces()), "another file starts from its own");
    }

    @Test
    void closingOrLinkingAPaneWithUnsavedEditsAsksFirst() {
        sideBySide();
        Pane right = window.panes.get(1);
        GuiActionRunner.execute(() -> {
            window.select(window.panes.get(0));
            var tf = right.state.dataset().transferFunction();
            tf.set(1, new ControlPoint(tf.point(1).value(), tf.point(1).color().withAlpha(0.42)));
            return null;
        });
        assertTrue(GuiActionRunner.execute(() -> right.hasUnsavedEdits()));
        // single view would close the right pane: No keeps both, and the layout box says so
        fixture.comboBox("compare-layout").selectItem("single view");
        GuiTestSupport.answer(fixture, java.util.regex.Pattern.compile(".*unsaved transfer-function edits.*"), false);
        assertEquals(2, GuiActionRunner.execute(() -> window.panes.size()));
        assertEquals("1 x 2", GuiActionRunner.execute(() -> window.explorePanel.layout.getSelectedItem()));
        // linking would give the right pane the left one's function: No keeps it, unlinked
        fixture.checkBox("compare-link-tf").click();
        GuiTestSupport.answer(fixture, java.util.regex.Pattern.compile(".*unsaved edits, which linking replaces.*"), false);
        assertFalse(GuiActionRunner.execute(() -> window.explorePanel.linkTransferFunctions.isSelected()));
        assertEquals(0.42, GuiActionRunner.execute(() -> right.state.dataset().transferFunction().point(1).color().a()), 1e-12);
        // Yes closes it
        fixture.comboBox("compare-layout").selectItem("single view");
        GuiTestSupport.answer(fixture, java.util.regex.Pattern.compile(".*unsaved transfer-function edits.*"), true);
        GuiTestSupport.waitFor("one pane", 30, () -> onEdt(() -> window.panes.size() == 1));
    }

    @Test
    void closingTheSelectedPaneWithEditsAsksFromTheMenuTooAndALinkedEditIsNotAskedAbout() {
        sideBySide();
        Pane right = window.panes.get(1);
        GuiActionRunner.execute(() -> {
            window.select(right);
            var tf = right.state.dataset().transferFunction();
            tf.set(1, new ControlPoint(tf.point(1).value(), tf.point(1).color().withAlpha(0.42)));
            return null;
        });
        // View > Compare > Single view, with the selected (right) pane's edits: asked, naming the pane and its file, and
        // No keeps both
        SwingUtilities.invokeLater(() -> window.choosePaneCount(1));
        GuiTestSupport.answer(fixture, java.util.regex.Pattern.compile(
                "The right pane \\(impact-a\\.pvd\\) would close with unsaved transfer-function edits\\. Close it anyway\\?"), false);
        assertEquals(2, GuiActionRunner.execute(() -> window.panes.size()));
        // linked (Yes to linking over the right pane's edits): its functions are the left one's, so closing it loses
        // nothing and asks nothing
        GuiActionRunner.execute(() -> window.select(window.panes.get(0)));
        SwingUtilities.invokeLater(() -> window.setLinkTransferFunctions(true));
        GuiTestSupport.answer(fixture, java.util.regex.Pattern.compile(".*unsaved edits, which linking replaces.*"), true);
        GuiTestSupport.waitFor("linked", 10, () -> onEdt(() -> right.state.dataset().transferFunction()
                == window.panes.get(0).state.dataset().transferFunction()));
        GuiActionRunner.execute(() -> {
            var shared = window.panes.get(0).state.dataset().transferFunction();
            shared.set(1, new ControlPoint(shared.point(1).value(), shared.point(1).color().withAlpha(0.3)));
            window.choosePaneCount(1);
            return null;
        });
        assertEquals(1, GuiActionRunner.execute(() -> window.panes.size()), "closed without a question");
    }

    @Test
    void aFileLoadingForAPaneThatClosesIsNotOpenedOverAnotherPanesUnsavedEdits() {
        sideBySide();
        Pane left = window.panes.get(0);
        Pane right = window.panes.get(1);
        var before = GuiActionRunner.execute(() -> left.state.dataset());
        Path brain = TestData.dataset("fld/mni-t1.fld");
        GuiActionRunner.execute(() -> {
            var tf = left.state.dataset().transferFunction();
            tf.set(1, new ControlPoint(tf.point(1).value(), tf.point(1).color().withAlpha(0.42)));
            window.select(right);
            window.load(brain);
            window.setPaneCount(1);
            return null;
        });
        GuiTestSupport.waitFor("the load to end", 60, () -> onEdt(() -> !window.loadPanel.cancel.isEnabled()));
        assertSame(before, GuiActionRunner.execute(() -> left.state.dataset()), "the left pane's dataset and edits stay");
        assertTrue(GuiActionRunner.execute(() -> window.statusText()).startsWith("Loading cancelled: its pane was closed"),
                GuiActionRunner.execute(() -> window.statusText()));
    }

    private void drag(Pane p) {
        java.awt.Dimension d = GuiActionRunner.execute(() -> p.view.getSize());
        Point start = new Point(d.width / 2, d.height / 2);
        GuiTestSupport.Pointer pointer = GuiTestSupport.pressAt(robot, p.view, start, MouseButton.LEFT_BUTTON);
        for (int i = 1; i <= 10; i++) {
            pointer.moveTo(new Point(start.x + 8 * i, start.y + 3 * i));
        }
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
    }
}
