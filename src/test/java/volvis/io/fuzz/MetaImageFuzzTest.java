package volvis.io.fuzz;

import static volvis.io.fuzz.FuzzSupport.ascii;
import static volvis.io.fuzz.FuzzSupport.concat;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Stream;
import java.util.zip.DeflaterOutputStream;
import org.junit.jupiter.params.provider.MethodSource;
import volvis.volume.DataType;

/**
 * MetaImage through {@code VolumeIO.open}: an input without {@link FuzzSupport#DATA_MARK} is a
 * {@code input.mha}; with it, the bytes before are {@code input.mhd} and those after its data file
 * {@code input.raw} (the seeds' {@code ElementDataFile = input.raw}).
 */
class MetaImageFuzzTest {
    @MethodSource("seeds")
    @FuzzTest(maxDuration = "30s")
    void metaImage(byte[] input) throws IOException {
        Path dir = FuzzSupport.freshDir();
        int mark = FuzzSupport.markAt(input);
        Path file;
        if (mark < 0) {
            file = FuzzSupport.write(dir.resolve("input.mha"), input);
        } else {
            FuzzSupport.write(dir.resolve("input.raw"), FuzzSupport.after(input, mark));
            file = FuzzSupport.write(dir.resolve("input.mhd"), FuzzSupport.before(input, mark));
        }
        FuzzSupport.openAndReadAll(file, dir);
    }

    static Stream<byte[]> seeds() throws IOException {
        List<byte[]> seeds = FuzzSupport.list();
        String base = "ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nElementSpacing = 1 1 2\nOffset = 0 0 0\n"
                + "TransformMatrix = 1 0 0 0 1 0 0 0 1\n";
        byte[] shorts = FuzzSupport.ramp(DataType.SHORT, 64, ByteOrder.LITTLE_ENDIAN);
        seeds.add(concat(ascii(base + "ElementType = MET_SHORT\nBinaryDataByteOrderMSB = False\nElementDataFile = LOCAL\n"), shorts));
        seeds.add(concat(ascii(base + "ElementType = MET_FLOAT\nElementByteOrderMSB = True\nElementNumberOfChannels = 2\n"
                + "ElementDataFile = LOCAL\n"), FuzzSupport.ramp(DataType.FLOAT, 128, ByteOrder.BIG_ENDIAN)));
        ByteArrayOutputStream z = new ByteArrayOutputStream();
        try (DeflaterOutputStream d = new DeflaterOutputStream(z)) {
            d.write(FuzzSupport.ramp(DataType.BYTE, 64, ByteOrder.LITTLE_ENDIAN));
        }
        seeds.add(concat(ascii(base + "ElementType = MET_UCHAR\nCompressedData = True\nCompressedDataSize = " + z.size()
                + "\nElementDataFile = LOCAL\n"), z.toByteArray()));
        seeds.add(concat(ascii("NDims = 4\nDimSize = 4 4 2 2\nElementType = MET_USHORT\nElementDataFile = LOCAL\n"), shorts));
        seeds.add(FuzzSupport.join(ascii(base + "ElementType = MET_SHORT\nHeaderSize = 4\nElementDataFile = input.raw\n"),
                concat(new byte[4], shorts)));
        seeds.add(FuzzSupport.join(ascii(base + "ElementType = MET_SHORT\nHeaderSize = -1\nElementDataFile = LIST\n"
                + "input.raw\ninput.raw\ninput.raw\ninput.raw\n"), Arrays.copyOf(shorts, 32)));
        seeds.add(FuzzSupport.join(ascii(base + "ElementType = MET_DOUBLE\nElementDataFile = input.raw\n"),
                FuzzSupport.ramp(DataType.DOUBLE, 64, ByteOrder.LITTLE_ENDIAN)));
        // the shared MR head's header, cropped to 8 x 8 x 2 voxels of its data
        byte[] head = FuzzSupport.shared("mhd/HeadMRVolume.mhd");
        byte[] raw = FuzzSupport.shared("mhd/HeadMRVolume.raw");
        if (head != null && raw != null) {
            String h = new String(head, StandardCharsets.ISO_8859_1).replace("DimSize = 48 62 42", "DimSize = 8 8 2")
                    .replace("ElementDataFile = HeadMRVolume.raw", "ElementDataFile = input.raw");
            seeds.add(FuzzSupport.join(ascii(h), Arrays.copyOf(raw, 8 * 8 * 2)));
        }
        return seeds.stream();
    }
}
