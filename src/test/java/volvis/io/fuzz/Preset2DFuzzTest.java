package volvis.io.fuzz;

import static volvis.io.fuzz.FuzzSupport.ascii;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.provider.MethodSource;
import volvis.io.FileFormatException;
import volvis.io.PresetIO;

/** 2D transfer functions (our widget JSON, README: 2D transfer functions) through {@code PresetIO.read2D}. */
class Preset2DFuzzTest {
    @MethodSource("seeds")
    @FuzzTest(maxDuration = "30s")
    void preset2D(byte[] input) throws IOException {
        Path dir = FuzzSupport.freshDir();
        Path file = FuzzSupport.write(dir.resolve("input.json"), input);
        FuzzSupport.withinDeadline(() -> {
            try {
                PresetIO.read2D(file);
            } catch (FileFormatException e) {
                FuzzSupport.assertNamesFile(e, dir);
            }
            return null;
        });
    }

    static Stream<byte[]> seeds() {
        List<byte[]> seeds = FuzzSupport.list();
        seeds.add(ascii("{\"format\": \"volvis-tf2d\", \"version\": 1,\n"
                + " \"widgets\": [{\"baseIntensity\": 1000, \"radius\": 4.0, \"opacity\": 0.8, \"color\": [1.0, 0.9, 0.8]}]}"));
        seeds.add(ascii("{\"format\": \"volvis-tf2d\", \"version\": 1, \"widgets\": ["
                + "{\"baseIntensity\": -5e2, \"radius\": 0.5, \"opacity\": 1, \"color\": [0, 0, 1]},"
                + "{\"baseIntensity\": 3000, \"radius\": 100, \"opacity\": 0, \"color\": [1, 0, 0]}]}"));
        seeds.add(ascii("{\"format\": \"volvis-tf2d\", \"widgets\": []}"));
        return seeds.stream();
    }
}
