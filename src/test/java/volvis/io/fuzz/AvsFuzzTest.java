package volvis.io.fuzz;

import static volvis.io.fuzz.FuzzSupport.ascii;
import static volvis.io.fuzz.FuzzSupport.concat;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.provider.MethodSource;
import volvis.volume.DataType;

/** AVS field files ({@code .fld}) through {@code VolumeIO.open}: see docs/RELIABILITY.md, Fuzzing. */
class AvsFuzzTest {
    @MethodSource("seeds")
    @FuzzTest(maxDuration = "30s")
    void avs(byte[] input) throws IOException {
        Path dir = FuzzSupport.freshDir();
        FuzzSupport.openAndReadAll(FuzzSupport.write(dir.resolve("input.fld"), input), dir);
    }

    static Stream<byte[]> seeds() {
        List<byte[]> seeds = FuzzSupport.list();
        for (DataType t : List.of(DataType.BYTE, DataType.SHORT, DataType.USHORT, DataType.INT, DataType.FLOAT)) {
            seeds.add(concat(ascii("# AVS field file\nndim=3\ndim1=4\ndim2=4\ndim3=4\nnspace=3\nveclen=1\ndata="
                    + t.label() + "\nfield=uniform\nmin_ext=0 0 0\nmax_ext=3 3 6\nlabel=ramp\n\f\f"),
                    FuzzSupport.ramp(t, 64, ByteOrder.LITTLE_ENDIAN)));
        }
        // the real header of the CT head, cropped to 8 x 8 x 2 voxels
        byte[] head = FuzzSupport.shared("fld/headsq-ct.fld");
        if (head != null) {
            String h = new String(head, 0, indexOfFormFeeds(head), java.nio.charset.StandardCharsets.ISO_8859_1)
                    .replace("dim1=64", "dim1=8").replace("dim2=64", "dim2=8").replace("dim3=93", "dim3=2");
            seeds.add(concat(ascii(h + "\f\f"), java.util.Arrays.copyOfRange(head, indexOfFormFeeds(head) + 2,
                    indexOfFormFeeds(head) + 2 + 8 * 8 * 2 * 2)));
        }
        return seeds.stream();
    }

    private static int indexOfFormFeeds(byte[] b) {
        for (int i = 0; i + 1 < b.length; i++) {
            if (b[i] == 0x0C && b[i + 1] == 0x0C) {
                return i;
            }
        }
        throw new IllegalStateException("no form feeds");
    }
}
