package volvis.io;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import volvis.volume.Volume;

/** Writes a {@link Volume} as an AVS field file that {@link AvsReader} (and the course framework) reads. */
public final class AvsWriter {
    private AvsWriter() {
    }

    public static void write(Volume v, Path file, String comment) throws IOException {
        double[] o = v.origin();
        StringBuilder h = new StringBuilder("# AVS field file\n");
        if (comment != null) {
            for (String line : comment.split("\n")) {
                h.append("# ").append(line).append('\n');
            }
        }
        h.append("ndim=3\n");
        h.append("dim1=").append(v.nx()).append('\n');
        h.append("dim2=").append(v.ny()).append('\n');
        h.append("dim3=").append(v.nz()).append('\n');
        h.append("nspace=3\nveclen=1\n");
        h.append("data=").append(v.type().label()).append('\n');
        h.append("field=uniform\n");
        h.append("label=").append(v.name()).append('\n');
        h.append(String.format(Locale.ROOT, "min_ext=%s %s %s%n", num(o[0]), num(o[1]), num(o[2])));
        double[] e = v.extent();
        h.append(String.format(Locale.ROOT, "max_ext=%s %s %s%n", num(o[0] + e[0]), num(o[1] + e[1]), num(o[2] + e[2])));
        try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(file), 1 << 16)) {
            out.write(h.toString().getBytes(StandardCharsets.US_ASCII));
            out.write(new byte[] {0x0C, 0x0C});
            ByteBuffer buf = ByteBuffer.allocate(1 << 16).order(ByteOrder.LITTLE_ENDIAN);
            for (float f : v.values()) {
                if (buf.remaining() < 4) {
                    out.write(buf.array(), 0, buf.position());
                    buf.clear();
                }
                switch (v.type()) {
                    case BYTE -> buf.put((byte) Math.round(f));
                    case SHORT, USHORT -> buf.putShort((short) Math.round(f));
                    case INT -> buf.putInt(Math.round(f));
                    case FLOAT -> buf.putFloat(f);
                    default -> throw new AssertionError(v.type());
                }
            }
            out.write(buf.array(), 0, buf.position());
        }
    }

    private static String num(double d) {
        return d == Math.rint(d) && Math.abs(d) < 1e15 ? Long.toString((long) d) : Double.toString(d);
    }
}
