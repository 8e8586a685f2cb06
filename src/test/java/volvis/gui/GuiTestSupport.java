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
import org.assertj.swing.core.MouseButton;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.fixture.FrameFixture;
import org.assertj.swing.fixture.JOptionPaneFixture;
import org.assertj.swing.timing.Timeout;
import volvis.TestData;

final class GuiTestSupport {
    private GuiTestSupport() {
    }

    /** Skips without a display, except under CI, where a missing display is a failure. */
    /**
     * Ends a GUI test: the fixture's clean-up (its window disposed, the robot and the screen lock released), or,
     * when the set-up failed after the robot and before the fixture (a dataset missing under CI, a window that
     * would not open), the robot's own. Without it the screen lock stays held and the next test's robot waits for
     * it for ever: the run hangs instead of failing.
     */
    static void cleanUp(FrameFixture fixture, org.assertj.swing.core.Robot robot) {
        if (fixture != null) {
            fixture.cleanUp();
        } else if (robot != null) {
            robot.cleanUp();
        }
    }

    static void requireDisplay() {
        if (GraphicsEnvironment.isHeadless()) {
            if (TestData.underCi()) {
                fail("no display under CI=true: run the tests under xvfb-run");
            }
            assumeTrue(false, "no display");
        }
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
        long end = System.nanoTime() + 5_000_000_000L;
        while (System.nanoTime() < end && GuiActionRunner.execute(button::isShowing)) {
            pause();
        }
        if (GuiActionRunner.execute(button::isShowing)) {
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
        long end = System.nanoTime() + 3_000_000_000L;
        while (System.nanoTime() < end && !item.equals(String.valueOf(GuiActionRunner.execute(box::getSelectedItem)))) {
            pause();
        }
        if (!item.equals(String.valueOf(GuiActionRunner.execute(box::getSelectedItem)))) {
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
            long end = System.nanoTime() + 5_000_000_000L;
            while (System.nanoTime() < end && fired.get() == 0) {
                pause();
            }
            if (fired.get() == 0) {
                GuiActionRunner.execute(() -> target.doClick());
            }
        } finally {
            GuiActionRunner.execute(() -> target.removeActionListener(count));
        }
    }

    /**
     * Clicks {@code c} at {@code at} with the robot, as {@link #click} does for buttons: if no press
     * reaches {@code c} within 5 s (a robot click can be lost while the window is still settling), the
     * robot clicks once more. A press that arrives and does the wrong thing is left for the test to see;
     * this only makes sure that the component heard the click. Fails if neither click arrived.
     */
    static void clickAt(org.assertj.swing.core.Robot robot, Component c, Point at, MouseButton button, int times) {
        java.util.List<String> presses = new java.util.concurrent.CopyOnWriteArrayList<>();
        java.awt.event.MouseListener heard = new java.awt.event.MouseAdapter() {
            @Override
            public void mousePressed(java.awt.event.MouseEvent e) {
                presses.add(e.getX() + "," + e.getY());
            }
        };
        GuiActionRunner.execute(() -> c.addMouseListener(heard));
        try {
            for (int attempt = 0; attempt < 2 && presses.isEmpty(); attempt++) {
                robot.click(c, at, button, times);
                long end = System.nanoTime() + 5_000_000_000L;
                while (System.nanoTime() < end && presses.isEmpty()) {
                    pause();
                }
            }
            if (presses.isEmpty()) {
                fail("two robot clicks at " + at.x + "," + at.y + " never reached " + c.getName() + " (" + windows() + ")");
            }
        } finally {
            GuiActionRunner.execute(() -> c.removeMouseListener(heard));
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
