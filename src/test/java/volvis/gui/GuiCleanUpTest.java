package volvis.gui;

import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.time.Duration;
import org.assertj.swing.core.BasicRobot;
import org.assertj.swing.core.Robot;
import org.junit.jupiter.api.Test;

/**
 * The GUI tests' clean-up releases AssertJ Swing's screen lock when a set-up failed after its robot and before its
 * fixture: the next test's robot then gets the lock at once, where it used to wait for it for ever and hang the run.
 */
class GuiCleanUpTest {
    @Test
    void aRobotWhoseFixtureWasNeverMadeReleasesTheScreenLock() {
        GuiTestSupport.requireDisplay();
        Robot first = BasicRobot.robotWithNewAwtHierarchy();
        // as a set-up that threw between the robot and the fixture leaves it
        GuiTestSupport.cleanUp(null, first);
        Robot second = assertTimeoutPreemptively(Duration.ofSeconds(30), BasicRobot::robotWithNewAwtHierarchy,
                "the next robot waits for the screen lock the first one kept");
        GuiTestSupport.cleanUp(null, second);
    }
}
