package volvis.io.fuzz;

import static volvis.io.fuzz.FuzzSupport.ascii;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.provider.MethodSource;
import volvis.io.FileFormatException;
import volvis.io.PresetIO;

/** 1D transfer-function presets (ParaView's JSON layout) through {@code PresetIO.read1D}. */
class Preset1DFuzzTest {
    @MethodSource("seeds")
    @FuzzTest(maxDuration = "30s")
    void preset1D(byte[] input) throws IOException {
        Path dir = FuzzSupport.freshDir();
        Path file = FuzzSupport.write(dir.resolve("input.json"), input);
        FuzzSupport.withinDeadline(() -> {
            try {
                PresetIO.read1D(file);
            } catch (FileFormatException e) {
                FuzzSupport.assertNamesFile(e, dir);
            }
            return null;
        });
    }

    static Stream<byte[]> seeds() {
        List<byte[]> seeds = FuzzSupport.list();
        seeds.add(ascii("[{\"Name\": \"ramp\", \"RGBPoints\": [0, 0, 0, 0, 255, 1, 1, 1],"
                + " \"Points\": [0, 0, 0.5, 0, 255, 1, 0.5, 0]}]"));
        seeds.add(ascii("[{\"Name\": \"sharp\", \"ColorSpace\": \"RGB\", \"RGBPoints\": [-1000, 0.1, 0.2, 0.3, 0, 1, 0, 0, 3000, 1, 1, 1],"
                + " \"Points\": [-1000, 0, 0.2, 1, 0, 0.3, 0.8, 0.5, 3000, 1, 0.5, 0]}, {\"Name\": \"second\"}]"));
        try {
            seeds.add(Files.readAllBytes(Paths.get("src/main/resources/volvis/presets/ct-stent.json")));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        byte[] bench = FuzzSupport.sharedBench("tf-mni-brain.json");
        if (bench != null) {
            seeds.add(bench);
        }
        return seeds.stream();
    }
}
