package volvis.gui;

import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.awt.GraphicsEnvironment;
import java.util.function.BooleanSupplier;
import volvis.TestData;

final class GuiTestSupport {
    private GuiTestSupport() {
    }

    /** Skips without a display, except under CI, where a missing display is a failure. */
    static void requireDisplay() {
        if (GraphicsEnvironment.isHeadless()) {
            if (TestData.underCi()) {
                fail("no display under CI=true: run the tests under xvfb-run");
            }
            assumeTrue(false, "no display");
        }
    }

    /** Polls {@code condition} from the test thread until it holds or {@code seconds} pass. */
    static void waitFor(String what, double seconds, BooleanSupplier condition) {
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
        fail("timed out after " + seconds + " s waiting for " + what);
    }
}
