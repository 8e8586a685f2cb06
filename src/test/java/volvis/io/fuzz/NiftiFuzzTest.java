package volvis.io.fuzz;

import static volvis.io.fuzz.FuzzSupport.concat;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.provider.MethodSource;
import volvis.volume.DataType;

/**
 * NIfTI-1 and NIfTI-2 through {@code VolumeIO.open}: an input without {@link FuzzSupport#DATA_MARK}
 * is {@code input.nii} ({@code input.nii.gz} if it starts with gzip's magic); with it, the bytes
 * before are {@code input.hdr} and those after {@code input.img}.
 */
class NiftiFuzzTest {
    @MethodSource("seeds")
    @FuzzTest(maxDuration = "30s")
    void nifti(byte[] input) throws IOException {
        Path dir = FuzzSupport.freshDir();
        int mark = FuzzSupport.markAt(input);
        Path file;
        if (mark >= 0) {
            FuzzSupport.write(dir.resolve("input.img"), FuzzSupport.after(input, mark));
            file = FuzzSupport.write(dir.resolve("input.hdr"), FuzzSupport.before(input, mark));
        } else if (input.length >= 2 && (input[0] & 0xff) == 0x1f && (input[1] & 0xff) == 0x8b) {
            file = FuzzSupport.write(dir.resolve("input.nii.gz"), input);
        } else {
            file = FuzzSupport.write(dir.resolve("input.nii"), input);
        }
        FuzzSupport.openAndReadAll(file, dir);
    }

    static Stream<byte[]> seeds() {
        List<byte[]> seeds = FuzzSupport.list();
        seeds.add(concat(nifti1(ByteOrder.LITTLE_ENDIAN, 4, 16, 352, new int[] {3, 4, 4, 4, 1}, "n+1"),
                new byte[4], FuzzSupport.ramp(DataType.SHORT, 64, ByteOrder.LITTLE_ENDIAN)));
        seeds.add(concat(nifti1(ByteOrder.BIG_ENDIAN, 16, 32, 352, new int[] {4, 4, 4, 2, 2}, "n+1"),
                new byte[4], FuzzSupport.ramp(DataType.FLOAT, 64, ByteOrder.BIG_ENDIAN)));
        seeds.add(FuzzSupport.gzip(concat(nifti1(ByteOrder.LITTLE_ENDIAN, 2, 8, 352, new int[] {5, 4, 4, 2, 1, 2}, "n+1"),
                new byte[4], FuzzSupport.ramp(DataType.BYTE, 64, ByteOrder.LITTLE_ENDIAN))));
        seeds.add(FuzzSupport.join(nifti1(ByteOrder.LITTLE_ENDIAN, 512, 16, 0, new int[] {3, 4, 4, 4}, "ni1"),
                FuzzSupport.ramp(DataType.USHORT, 64, ByteOrder.LITTLE_ENDIAN)));
        seeds.add(concat(nifti2(ByteOrder.LITTLE_ENDIAN, 64, 64, 544, new long[] {3, 4, 4, 4}),
                new byte[4], FuzzSupport.ramp(DataType.DOUBLE, 64, ByteOrder.LITTLE_ENDIAN)));
        // the shared MNI template's header (its sform and scaling), cropped to 4 x 4 x 4 voxels
        byte[] mni = FuzzSupport.shared("nifti/avg152T1_RL.nii.gz");
        if (mni != null) {
            byte[] h = FuzzSupport.gunzipHead(mni, 352);
            ByteBuffer b = ByteBuffer.wrap(h).order(ByteOrder.LITTLE_ENDIAN);
            ByteOrder order = b.getInt(0) == 348 ? ByteOrder.LITTLE_ENDIAN : ByteOrder.BIG_ENDIAN;
            b.order(order);
            b.putShort(40, (short) 3).putShort(42, (short) 4).putShort(44, (short) 4).putShort(46, (short) 4);
            int bytes = b.getShort(72) / 8;
            seeds.add(FuzzSupport.gzip(concat(h, FuzzSupport.ramp(bytes == 2 ? DataType.SHORT : DataType.BYTE, 64, order))));
        }
        return seeds.stream();
    }

    /** A NIfTI-1 header: dim (dim[0] first), datatype code and bits, vox_offset, a scaled sform. */
    static byte[] nifti1(ByteOrder order, int datatype, int bitpix, int voxOffset, int[] dim, String magic) {
        ByteBuffer b = ByteBuffer.allocate(348).order(order);
        b.putInt(0, 348);
        for (int i = 0; i < dim.length; i++) {
            b.putShort(40 + 2 * i, (short) dim[i]);
        }
        b.putShort(70, (short) datatype).putShort(72, (short) bitpix);
        for (int i = 0; i < 8; i++) {
            b.putFloat(76 + 4 * i, i == 0 ? -1 : 1.5f);
        }
        b.putFloat(108, voxOffset).putFloat(112, 2).putFloat(116, -10);
        b.putShort(252, (short) 1).putShort(254, (short) 2);
        b.putFloat(256, 0).putFloat(260, 0.6f).putFloat(264, 0.8f); // quatern b, c, d
        float[] srow = {1.5f, 0, 0, -3, 0, 1.5f, 0, -3, 0, 0, 1.5f, -3};
        for (int i = 0; i < 12; i++) {
            b.putFloat(280 + 4 * i, srow[i]);
        }
        b.position(344);
        b.put(magic.getBytes(StandardCharsets.ISO_8859_1));
        return b.array();
    }

    /** A NIfTI-2 header with a qform and sform of 0 (pixdim spacing). */
    static byte[] nifti2(ByteOrder order, int datatype, int bitpix, long voxOffset, long[] dim) {
        ByteBuffer b = ByteBuffer.allocate(540).order(order);
        b.putInt(0, 540);
        b.position(4);
        b.put(new byte[] {'n', '+', '2', 0, '\r', '\n', 0x1a, '\n'});
        b.putShort(12, (short) datatype).putShort(14, (short) bitpix);
        for (int i = 0; i < dim.length; i++) {
            b.putLong(16 + 8 * i, dim[i]);
        }
        for (int i = 0; i < 8; i++) {
            b.putDouble(104 + 8 * i, 1);
        }
        b.putLong(168, voxOffset).putDouble(176, 1).putDouble(184, 0);
        return b.array();
    }
}
