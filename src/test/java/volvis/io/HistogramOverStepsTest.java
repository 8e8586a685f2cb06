package volvis.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import volvis.volume.Histogram;

/**
 * {@link Dataset#histogramOver}, which the window's "all steps" histogram and figure's rows of times use: the counts of
 * the steps asked for, over their joint range, each step read on its own; progress to 1; an interrupted thread stops.
 */
class HistogramOverStepsTest {
    @TempDir
    Path tmp;

    private Dataset series() throws Exception {
        // three steps of 8 voxels: 0..7, 10..17, 20..27
        for (int t = 0; t < 3; t++) {
            StringBuilder v = new StringBuilder();
            for (int i = 0; i < 8; i++) {
                v.append(10 * t + i).append(' ');
            }
            Files.writeString(tmp.resolve(String.format("step_%d.nrrd", t)),
                    "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nencoding: ascii\n\n" + v);
        }
        return VolumeIO.open(tmp);
    }

    @Test
    void theStepsAskedForAreCountedOverTheirJointRange() throws Exception {
        Dataset d = series();
        String f = d.fields().get(0).name();
        List<Double> heard = new ArrayList<>();
        // steps 0 and 2, and one out of range left out
        Histogram h = d.histogramOver(f, List.of(0, 2, 7), heard::add);
        Histogram want = Histogram.combined(List.of(d.read(f, 0, LoadProgress.NONE), d.read(f, 2, LoadProgress.NONE)), 0, 27, 256);
        assertEquals(16, h.total());
        assertEquals(0, h.min(), 0);
        for (int b = 0; b < 256; b++) {
            assertEquals(want.count(b), h.count(b), "bin " + b);
        }
        assertEquals(1.0, heard.get(heard.size() - 1), 0);
        Thread.currentThread().interrupt();
        try {
            assertThrows(java.io.InterruptedIOException.class, () -> d.histogramOver(f, List.of(0, 1), p -> { }));
        } finally {
            Thread.interrupted();
        }
    }
}
