package volvis.gui;

import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.awt.Component;
import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Window;
import java.util.Arrays;
import java.util.function.BooleanSupplier;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.SwingUtilities;
import org.assertj.swing.core.MouseButton;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.fixture.FrameFixture;
import org.assertj.swing.fixture.JOptionPaneFixture;
import org.assertj.swing.timing.Timeout;
import volvis.TestData;

final class GuiTestSupport {
    private GuiTestSupport() {
    }

    /**
     * Ends a GUI test: the fixture's clean-up (its window disposed, the robot and the screen lock released), or,
     * when the set-up failed after the robot and before the fixture (a dataset missing under CI, a window that
     * would not open), the robot's own. Without it the screen lock stays held and the next test's robot waits for
     * it for ever: the run hangs instead of failing. Then fails if the test saw a component of the window changed
     * off the event thread ({@link EventThreadCheck}).
     */
    static void cleanUp(FrameFixture fixture, org.assertj.swing.core.Robot robot) {
        if (fixture != null) {
            fixture.cleanUp();
        } else if (robot != null) {
            robot.cleanUp();
        }
        // the event thread alone touches the window's components (EventThreadCheck, watching since requireDisplay)
        java.util.List<String> offThread = EventThreadCheck.takeFound();
        if (!offThread.isEmpty()) {
            fail(offThread.size() + " change(s) of the window off the event thread; the first: " + offThread.get(0));
        }
    }

    /**
     * That {@code label} shows its text up to the first " (" (the message, before the times that follow it) whole: the
     * pixels that part needs are within the label's width.
     */
    static void assertLeadShown(javax.swing.JLabel label) {
        int[] room = GuiActionRunner.execute(() -> {
            String text = label.getText();
            int cut = text.indexOf(" (");
            String lead = cut >= 0 ? text.substring(0, cut) : text;
            java.awt.Insets in = label.getInsets();
            return new int[] {label.getWidth() - in.left - in.right, label.getFontMetrics(label.getFont()).stringWidth(lead)};
        });
        if (room[1] > room[0]) {
            fail("the status's message needs " + room[1] + " pixels, the label has " + room[0] + ": " + GuiActionRunner.execute(label::getText));
        }
    }

    /**
     * Skips without a display, except under CI, where a missing display is a failure; then watches the window's
     * components for changes off the event thread, which {@link #cleanUp} reports.
     */
    static void requireDisplay() {
        // the window writes its recent files: a run that does not point the preferences under target/ (an IDE's own
        // runner without the pom's argLine) would write the user's own
        String root = System.getProperty("java.util.prefs.userRoot");
        if (root == null || !root.contains("test-preferences")) {
            fail("java.util.prefs.userRoot is " + root + ": run the window's tests through Maven, which sets it under target/");
        }
        if (GraphicsEnvironment.isHeadless()) {
            if (TestData.underCi()) {
                fail("no display under CI=true: run the tests under xvfb-run");
            }
            assumeTrue(false, "no display");
        }
        EventThreadCheck.watch();
    }

    /**
     * Answers the question dialog the window shows (its message matching {@code message}) with Yes or
     * No, and waits until it has closed. A robot click that the dialog missed (it can arrive while the
     * dialog is still being shown) is followed by a press of the button itself, so that the test goes
     * on to what it checks instead of waiting on a dialog that is still open.
     */
    static void answer(FrameFixture fixture, Pattern message, boolean yes) {
        JOptionPaneFixture pane = fixture.optionPane(Timeout.timeout(20_000));
        if (message != null) {
            pane.requireMessage(message);
        }
        JButton button = (yes ? pane.yesButton() : pane.noButton()).target();
        (yes ? pane.yesButton() : pane.noButton()).click();
        if (!within(5, () -> !GuiActionRunner.execute(button::isShowing))) {
            GuiActionRunner.execute(() -> button.doClick());
        }
        waitFor("the question to close", 10, () -> !GuiActionRunner.execute(button::isShowing), GuiTestSupport::windows);
    }

    /**
     * Chooses {@code item} in the combo box named {@code name} as a user does, through its popup list;
     * if the robot's click missed the list (it can close before the click lands), the item is chosen on
     * the combo box itself, which fires the same action.
     */
    static void select(FrameFixture fixture, String name, String item) {
        var combo = fixture.comboBox(name);
        try {
            combo.selectItem(item);
        } catch (RuntimeException missed) {
            // the list closed under the robot: chosen below
        }
        javax.swing.JComboBox<?> box = combo.target();
        if (!within(3, () -> item.equals(String.valueOf(GuiActionRunner.execute(box::getSelectedItem))))) {
            GuiActionRunner.execute(() -> {
                box.hidePopup();
                for (int i = 0; i < box.getItemCount(); i++) {
                    if (item.equals(String.valueOf(box.getItemAt(i)))) {
                        box.setSelectedIndex(i);
                    }
                }
            });
        }
    }

    /**
     * Clicks {@code button} as a user does; if the robot's click has not fired the button's action within a few
     * seconds (on a loaded machine a click can be lost before it lands, as the combo box's above), clicks it on the
     * event thread instead, which fires the same action. The action runs once either way, so a check box or toggle
     * is not turned back.
     */
    static void click(org.assertj.swing.fixture.AbstractButtonFixture<?, ? extends javax.swing.AbstractButton> button) {
        javax.swing.AbstractButton target = button.target();
        java.util.concurrent.atomic.AtomicInteger fired = new java.util.concurrent.atomic.AtomicInteger();
        java.awt.event.ActionListener count = e -> fired.incrementAndGet();
        GuiActionRunner.execute(() -> target.addActionListener(count));
        try {
            try {
                button.click();
            } catch (RuntimeException missed) {
                // the robot could not click it (it reports why): clicked below
            }
            if (!within(5, () -> fired.get() > 0)) {
                GuiActionRunner.execute(() -> target.doClick());
            }
        } finally {
            GuiActionRunner.execute(() -> target.removeActionListener(count));
        }
    }

    /**
     * Clicks {@code c} at {@code at} with the robot, as {@link #click} does for buttons: the pointer's aim is checked
     * first ({@link Pointer}), and if no press reaches {@code c} within 5 s (a robot click can be lost while the window
     * is still settling) the robot clicks once more. A press that arrives and does the wrong thing is left for the
     * test to see. Fails if neither click arrived. Returns where the presses landed (for a failure's message).
     */
    static String clickAt(org.assertj.swing.core.Robot robot, Component c, Point at, MouseButton button, int times) {
        Pointer p = new Pointer(robot, c, at);
        return p.untilPressed(at, () -> robot.click(c, p.shifted(at), button, times), () -> { });
    }

    /**
     * Presses {@code button} on {@code c} at {@code at} with the robot and leaves it pressed, as {@link #clickAt}
     * does (a press that did not arrive is released and made again). The drag goes on through the returned pointer.
     */
    static Pointer pressAt(org.assertj.swing.core.Robot robot, Component c, Point at, MouseButton button) {
        Pointer p = new Pointer(robot, c, at);
        p.pressed = p.untilPressed(at, () -> robot.pressMouse(c, p.shifted(at), button), () -> robot.releaseMouse(button));
        return p;
    }

    /**
     * At the end of a window test's set-up: checks that the robot's pointer lands where it aims in {@code w} (see
     * {@link Pointer}). If it does not, the window is moved a pixel and back, which makes Java ask the X server to
     * place it again, and the aim is checked once more; a mismatch is said on stderr. Seen under Xvfb: a new window
     * off by 100,100 (Java's idea of its place stale by AssertJ's placement at 100, 100), and 0,0 after the move.
     * Without this the robot's own clicks on buttons, lists and fields would aim as Java sees the window.
     */
    static void settle(org.assertj.swing.core.Robot robot, Window w) {
        Component content = GuiActionRunner.execute(() -> ((javax.swing.RootPaneContainer) w).getContentPane());
        Point centre = GuiActionRunner.execute(() -> new Point(content.getWidth() / 2, content.getHeight() / 2));
        Pointer first = new Pointer(robot, content, centre);
        if (first.correction().equals("0,0")) {
            return;
        }
        GuiActionRunner.execute(() -> {
            Point at = w.getLocation();
            w.setLocation(at.x + 1, at.y + 1);
            w.setLocation(at);
        });
        robot.waitForIdle();
        Pointer again = new Pointer(robot, content, centre);
        System.err.println("GuiTestSupport: the robot's aim in the new window was off by " + first.correction()
                + "; after moving the window a pixel and back, by " + again.correction());
    }

    /** Moves the robot's pointer to {@code at} in {@code c}, its aim checked ({@link Pointer}), and leaves it there. */
    static Pointer pointAt(org.assertj.swing.core.Robot robot, Component c, Point at) {
        return new Pointer(robot, c, at);
    }

    /**
     * The robot's pointer over one component, its aim checked. Under Xvfb, Java's idea of where a window lies on
     * screen and the X server's can differ: a test's press once landed 100 px up and left of where the robot aimed,
     * and the drag's moves with it (the window had been placed at 100, 100 by AssertJ). Made, it moves the pointer to
     * a point of the component, sees where that motion lands in it, and shifts every later point by the difference.
     */
    static final class Pointer {
        private final org.assertj.swing.core.Robot robot;
        private final Component c;
        private int dx;
        private int dy;
        /** Where the press of {@link #pressAt} landed ("x,y [screen ...]"), for a failure's message. */
        String pressed = "";

        Pointer(org.assertj.swing.core.Robot robot, Component c, Point at) {
            this.robot = robot;
            this.c = c;
            aim(at);
        }

        /** The point to ask the robot for so that the pointer lands at {@code p} in the component. */
        Point shifted(Point p) {
            return new Point(p.x + dx, p.y + dy);
        }

        /** Moves the pointer (a button may be held) to {@code p} in the component. */
        void moveTo(Point p) {
            robot.moveMouse(c, shifted(p));
        }

        /** The correction found, "dx,dy" (0,0 when Java and the X server agree). */
        String correction() {
            return dx + "," + dy;
        }

        private void aim(Point at) {
            java.util.List<Point> seen = new java.util.concurrent.CopyOnWriteArrayList<>();
            java.awt.event.AWTEventListener motion = e -> {
                if (e instanceof java.awt.event.MouseEvent m && m.getID() == java.awt.event.MouseEvent.MOUSE_MOVED
                        && SwingUtilities.getWindowAncestor(c) == SwingUtilities.getWindowAncestor(m.getComponent())) {
                    seen.add(SwingUtilities.convertPoint(m.getComponent(), m.getPoint(), c));
                }
            };
            java.awt.Toolkit.getDefaultToolkit().addAWTEventListener(motion, java.awt.AWTEvent.MOUSE_MOTION_EVENT_MASK);
            try {
                for (int attempt = 0; attempt < 3; attempt++) {
                    seen.clear();
                    // a move to where the pointer already is makes no event: a few pixels aside first
                    robot.moveMouse(c, shifted(new Point(at.x + 3, at.y + 3)));
                    robot.moveMouse(c, shifted(at));
                    long end = System.nanoTime() + 2_000_000_000L;
                    Point last = null;
                    while (System.nanoTime() < end) {
                        Point p = seen.isEmpty() ? null : seen.get(seen.size() - 1);
                        if (p != null && p.equals(last)) {
                            break;
                        }
                        last = p;
                        pause();
                        pause();
                    }
                    if (last == null || last.equals(at)) {
                        // no motion seen (the pointer left the window?): the aim stays; the press's own check follows
                        if (dx != 0 || dy != 0) {
                            System.err.println("GuiTestSupport: the robot's aim on " + (c.getName() != null ? c.getName()
                                    : c.getClass().getSimpleName()) + " corrected by " + correction());
                        }
                        return;
                    }
                    dx += at.x - last.x;
                    dy += at.y - last.y;
                }
            } finally {
                java.awt.Toolkit.getDefaultToolkit().removeAWTEventListener(motion);
            }
        }

        /** Runs {@code act} until a press reaches the component, at most twice, with {@code undo} between; fails if none does. */
        private String untilPressed(Point at, Runnable act, Runnable undo) {
            java.util.List<String> presses = new java.util.concurrent.CopyOnWriteArrayList<>();
            java.awt.event.MouseListener heard = new java.awt.event.MouseAdapter() {
                @Override
                public void mousePressed(java.awt.event.MouseEvent e) {
                    Point on = c.getLocationOnScreen();
                    presses.add(e.getX() + "," + e.getY() + " [screen " + e.getXOnScreen() + "," + e.getYOnScreen() + ", component at "
                            + on.x + "," + on.y + ", aim corrected by " + correction() + "]");
                }
            };
            GuiActionRunner.execute(() -> c.addMouseListener(heard));
            try {
                for (int attempt = 0; attempt < 2 && presses.isEmpty(); attempt++) {
                    if (attempt > 0) {
                        undo.run();
                    }
                    act.run();
                    within(5, () -> !presses.isEmpty());
                }
                if (presses.isEmpty()) {
                    fail("two robot presses at " + at.x + "," + at.y + " never reached " + c.getName() + " (" + windows() + ")");
                }
                return String.join(" ", presses);
            } finally {
                GuiActionRunner.execute(() -> c.removeMouseListener(heard));
            }
        }
    }

    /** {@link #clickAt(org.assertj.swing.core.Robot, Component, Point, MouseButton, int)} once with the left button. */
    static void clickAt(org.assertj.swing.core.Robot robot, Component c, Point at) {
        clickAt(robot, c, at, MouseButton.LEFT_BUTTON, 1);
    }

    /** The windows showing now, for a timeout's message. */
    static String windows() {
        return GuiActionRunner.execute(() -> Arrays.stream(Window.getWindows()).filter(Window::isShowing)
                .map(w -> w.getClass().getSimpleName() + (w instanceof JDialog d ? " \"" + d.getTitle() + "\"" : ""))
                .collect(Collectors.joining(", ", "showing: [", "]")));
    }

    /** Polls {@code done} every 20 ms for up to {@code seconds}: true once it holds, false if the time ran out first. */
    private static boolean within(double seconds, BooleanSupplier done) {
        long end = System.nanoTime() + (long) (seconds * 1e9);
        while (!done.getAsBoolean()) {
            if (System.nanoTime() >= end) {
                return false;
            }
            pause();
        }
        return true;
    }

    private static void pause() {
        try {
            Thread.sleep(20);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** Polls {@code condition} from the test thread until it holds or {@code seconds} pass. */
    static void waitFor(String what, double seconds, BooleanSupplier condition) {
        waitFor(what, seconds, condition, () -> "");
    }

    /** As {@link #waitFor(String, double, BooleanSupplier)}; a timeout's message ends with {@code state}. */
    static void waitFor(String what, double seconds, BooleanSupplier condition, java.util.function.Supplier<String> state) {
        long end = System.nanoTime() + (long) (seconds * 1e9);
        while (System.nanoTime() < end) {
            if (condition.getAsBoolean()) {
                return;
            }
            try {
                Thread.sleep(20);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                fail("interrupted while waiting for " + what);
            }
        }
        String now = state.get();
        fail("timed out after " + seconds + " s waiting for " + what + (now.isEmpty() ? "" : " (" + now + ")"));
    }
}
