package volvis.io.fuzz;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.provider.MethodSource;
import volvis.io.VtiWriter;
import volvis.volume.DataType;

/** VTK image data ({@code .vti}) through {@code VolumeIO.open}: see docs/RELIABILITY.md, Fuzzing. */
class VtiFuzzTest {
    @MethodSource("seeds")
    @FuzzTest(maxDuration = "30s")
    void vti(byte[] input) throws IOException {
        Path dir = FuzzSupport.freshDir();
        FuzzSupport.openAndReadAll(FuzzSupport.write(dir.resolve("input.vti"), input), dir);
    }

    /** A 4 x 4 x 4 file of every encoding and compressor, both header widths and byte orders. */
    static Stream<byte[]> seeds() {
        List<byte[]> seeds = FuzzSupport.list();
        for (VtiWriter.Encoding e : VtiWriter.Encoding.values()) {
            for (VtiWriter.Compressor c : VtiWriter.Compressor.values()) {
                if (e == VtiWriter.Encoding.ASCII && c != VtiWriter.Compressor.NONE) {
                    continue;
                }
                seeds.add(small(e, c, false, ByteOrder.LITTLE_ENDIAN, DataType.SHORT));
            }
        }
        seeds.add(small(VtiWriter.Encoding.APPENDED_RAW, VtiWriter.Compressor.ZLIB, true, ByteOrder.BIG_ENDIAN, DataType.FLOAT));
        seeds.add(small(VtiWriter.Encoding.BINARY, VtiWriter.Compressor.NONE, true, ByteOrder.LITTLE_ENDIAN, DataType.DOUBLE));
        byte[] vase = FuzzSupport.shared("vti/vase.vti");
        if (vase != null) {
            seeds.add(vase);
        }
        return seeds.stream();
    }

    static byte[] small(VtiWriter.Encoding e, VtiWriter.Compressor c, boolean uint64, ByteOrder order, DataType type) {
        VtiWriter w = new VtiWriter().dims(4, 4, 4).add("density", type, 1, FuzzSupport.rampValues(64))
                .add("velocity", DataType.FLOAT, 3, FuzzSupport.rampValues(192));
        w.encoding = e;
        w.compressor = c;
        w.uint64 = uint64;
        w.order = order;
        try {
            return w.bytes();
        } catch (IOException ex) {
            throw new UncheckedIOException(ex);
        }
    }
}
