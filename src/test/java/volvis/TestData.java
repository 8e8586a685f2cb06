package volvis;

import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;

/**
 * The shared datasets, found through the system property {@code volvis.datasets} that Maven sets.
 * Tests that need them skip when they are absent, except under CI ({@code CI=true}), where they fail.
 */
public final class TestData {
    private TestData() {
    }

    public static boolean underCi() {
        return "true".equalsIgnoreCase(System.getenv("CI"));
    }

    /** The shared datasets folder; skips (or fails under CI) if it is missing. */
    public static Path datasets() {
        String p = System.getProperty("volvis.datasets", "../shared/datasets");
        Path dir = Paths.get(p);
        boolean present = Files.isDirectory(dir) && Files.isRegularFile(dir.resolve("expected.json"));
        if (!present) {
            if (underCi()) {
                fail("shared datasets missing at " + dir.toAbsolutePath() + " (required under CI=true)");
            }
            assumeTrue(false, "shared datasets not found at " + dir.toAbsolutePath());
        }
        return dir;
    }

    public static Path dataset(String relative) {
        return datasets().resolve(relative);
    }

    /**
     * A file of the shared bench folder beside the datasets (its VTK anchor's presets), or null when it is not there:
     * skipped by the caller on a user's machine, a failure under CI, where ../shared is whole.
     */
    public static Path bench(String name) {
        Path f = Paths.get(System.getProperty("volvis.datasets", "../shared/datasets")).resolveSibling("bench").resolve(name);
        if (!Files.isRegularFile(f)) {
            if (underCi()) {
                fail("shared bench file missing at " + f.toAbsolutePath() + " (required under CI=true)");
            }
            return null;
        }
        return f;
    }

    public static JsonObject expected() {
        try {
            return JsonParser.parseString(Files.readString(datasets().resolve("expected.json"))).getAsJsonObject();
        } catch (IOException e) {
            throw new IllegalStateException(e);
        }
    }

    /** A folder under target/ for files tests write and people look at. */
    public static Path output(String name) {
        Path dir = Paths.get(System.getProperty("volvis.target", "target"), name);
        try {
            Files.createDirectories(dir);
        } catch (IOException e) {
            throw new IllegalStateException(e);
        }
        return dir;
    }
}
