package volvis.io.fuzz;

import static volvis.io.fuzz.FuzzSupport.ascii;
import static volvis.io.fuzz.FuzzSupport.concat;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.provider.MethodSource;
import volvis.volume.DataType;

/**
 * NRRD through {@code VolumeIO.open}: an input without {@link FuzzSupport#DATA_MARK} is an attached
 * {@code input.nrrd}; with it, the bytes before are {@code input.nhdr} and those after its data file
 * {@code input.raw} (the seeds' {@code data file: input.raw}).
 */
class NrrdFuzzTest {
    @MethodSource("seeds")
    @FuzzTest(maxDuration = "30s")
    void nrrd(byte[] input) throws IOException {
        Path dir = FuzzSupport.freshDir();
        int mark = FuzzSupport.markAt(input);
        Path file;
        if (mark < 0) {
            file = FuzzSupport.write(dir.resolve("input.nrrd"), input);
        } else {
            FuzzSupport.write(dir.resolve("input.raw"), FuzzSupport.after(input, mark));
            file = FuzzSupport.write(dir.resolve("input.nhdr"), FuzzSupport.before(input, mark));
        }
        FuzzSupport.openAndReadAll(file, dir);
    }

    static Stream<byte[]> seeds() {
        List<byte[]> seeds = FuzzSupport.list();
        String base = "NRRD0004\n# fuzz seed\ndimension: 3\nsizes: 4 4 4\nspacings: 1 1 2\n";
        byte[] shorts = FuzzSupport.ramp(DataType.SHORT, 64, ByteOrder.LITTLE_ENDIAN);
        seeds.add(concat(ascii(base + "type: short\nendian: little\nencoding: raw\n\n"), shorts));
        seeds.add(concat(ascii(base + "type: float\nendian: big\nencoding: raw\n\n"),
                FuzzSupport.ramp(DataType.FLOAT, 64, ByteOrder.BIG_ENDIAN)));
        seeds.add(concat(ascii(base + "type: uchar\nencoding: gzip\n\n"), FuzzSupport.gzip(FuzzSupport.ramp(DataType.BYTE, 64, ByteOrder.LITTLE_ENDIAN))));
        StringBuilder text = new StringBuilder();
        for (int i = 0; i < 64; i++) {
            text.append(i).append(i % 8 == 7 ? "\n" : " ");
        }
        seeds.add(ascii(base + "type: int\nencoding: ascii\n\n" + text));
        seeds.add(ascii("NRRD0005\ndimension: 4\nsizes: 2 4 4 2\ntype: double\nendian: little\nencoding: hex\n"
                + "space: left-posterior-superior\nspace directions: none (1,0,0) (0,1,0) (0,0,1)\n"
                + "space origin: (0,0,0)\nkinds: vector domain domain domain\n\n" + "00".repeat(8 * 64)));
        seeds.add(FuzzSupport.join(ascii(base + "type: short\nendian: little\nencoding: raw\nbyte skip: 4\nline skip: 0\n"
                + "data file: input.raw\n"), concat(new byte[4], shorts)));
        seeds.add(FuzzSupport.join(ascii(base + "type: short\nendian: little\nencoding: raw\nbyte skip: -1\n"
                + "data file: LIST\ninput.raw\ninput.raw\ninput.raw\ninput.raw\n"), Arrays.copyOf(shorts, 32)));
        // the shared CT head's detached header, cropped to 8 x 8 x 2 voxels of its data
        byte[] head = FuzzSupport.shared("nrrd/headsq.nhdr");
        byte[] raw = FuzzSupport.shared("nrrd/headsq.raw");
        if (head != null && raw != null) {
            String h = new String(head, StandardCharsets.ISO_8859_1).replace("sizes: 64 64 93", "sizes: 8 8 2")
                    .replace("data file: headsq.raw", "data file: input.raw");
            seeds.add(FuzzSupport.join(ascii(h), Arrays.copyOf(raw, 8 * 8 * 2 * 2)));
        }
        return seeds.stream();
    }
}
