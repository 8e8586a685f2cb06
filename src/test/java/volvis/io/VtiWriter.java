package volvis.io;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Base64;
import java.util.List;
import java.util.Locale;
import java.util.zip.Deflater;
import net.jpountz.lz4.LZ4Factory;
import org.tukaani.xz.LZMA2Options;
import org.tukaani.xz.XZOutputStream;
import volvis.volume.DataType;

/**
 * Writes VTK XML image data for tests, in the layouts VTK's writer uses (written from VTK's
 * file-format documentation): what the shared files lack (big endian, LZ4, LZMA, vectors, extents
 * not at 0, directions) and damaged files.
 */
public final class VtiWriter {
    public enum Encoding { ASCII, BINARY, APPENDED_RAW, APPENDED_BASE64 }

    public enum Compressor { NONE, ZLIB, LZ4, LZMA }

    record Array(String name, DataType type, int components, double[] values) {
    }

    public Encoding encoding = Encoding.APPENDED_RAW;
    public Compressor compressor = Compressor.NONE;
    public boolean uint64 = false;
    public ByteOrder order = ByteOrder.LITTLE_ENDIAN;
    int blockSize = 32768;
    long[] extent = {0, 0, 0, 0, 0, 0};
    double[] origin = {0, 0, 0};
    double[] spacing = {1, 1, 1};
    double[] direction = null;
    String vtkType = "ImageData";
    final List<Array> arrays = new ArrayList<>();

    public VtiWriter dims(int nx, int ny, int nz) {
        extent = new long[] {0, nx - 1, 0, ny - 1, 0, nz - 1};
        return this;
    }

    public VtiWriter add(String name, DataType type, int components, double[] values) {
        arrays.add(new Array(name, type, components, values));
        return this;
    }

    static String typeName(DataType t) {
        return switch (t) {
            case CHAR -> "Int8";
            case BYTE -> "UInt8";
            case SHORT -> "Int16";
            case USHORT -> "UInt16";
            case INT -> "Int32";
            case UINT -> "UInt32";
            case LONG -> "Int64";
            case ULONG -> "UInt64";
            case FLOAT -> "Float32";
            case DOUBLE -> "Float64";
        };
    }

    byte[] raw(Array a) {
        ByteBuffer b = ByteBuffer.allocate(a.values.length * a.type.bytesPerSample()).order(order);
        for (double v : a.values) {
            switch (a.type) {
                case CHAR, BYTE -> b.put((byte) (long) v);
                case SHORT, USHORT -> b.putShort((short) (long) v);
                case INT, UINT -> b.putInt((int) (long) v);
                case LONG, ULONG -> b.putLong((long) v);
                case FLOAT -> b.putFloat((float) v);
                case DOUBLE -> b.putDouble(v);
            }
        }
        return b.array();
    }

    private byte[] word(long v) {
        ByteBuffer b = ByteBuffer.allocate(uint64 ? 8 : 4).order(order);
        if (uint64) {
            b.putLong(v);
        } else {
            b.putInt((int) v);
        }
        return b.array();
    }

    /** The header and the data of one array, as two byte runs (VTK base64-encodes them separately when compressed). */
    byte[][] binary(Array a) throws IOException {
        byte[] data = raw(a);
        if (compressor == Compressor.NONE) {
            return new byte[][] {word(data.length), data};
        }
        List<byte[]> blocks = new ArrayList<>();
        for (int at = 0; at < data.length; at += blockSize) {
            int n = Math.min(blockSize, data.length - at);
            blocks.add(compress(java.util.Arrays.copyOfRange(data, at, at + n)));
        }
        ByteArrayOutputStream h = new ByteArrayOutputStream();
        h.write(word(blocks.size()));
        h.write(word(blockSize));
        int last = data.length % blockSize;
        h.write(word(last));
        ByteArrayOutputStream d = new ByteArrayOutputStream();
        for (byte[] b : blocks) {
            h.write(word(b.length));
            d.write(b);
        }
        return new byte[][] {h.toByteArray(), d.toByteArray()};
    }

    /** One block compressed with this writer's compressor, as VTK writes it. */
    byte[] compress(byte[] block) throws IOException {
        return switch (compressor) {
            case ZLIB -> {
                Deflater def = new Deflater();
                def.setInput(block);
                def.finish();
                byte[] out = new byte[block.length * 2 + 64];
                int n = def.deflate(out);
                def.end();
                yield java.util.Arrays.copyOf(out, n);
            }
            case LZ4 -> LZ4Factory.safeInstance().fastCompressor().compress(block);
            case LZMA -> {
                ByteArrayOutputStream bo = new ByteArrayOutputStream();
                try (XZOutputStream x = new XZOutputStream(bo, new LZMA2Options(2))) {
                    x.write(block);
                }
                yield bo.toByteArray();
            }
            case NONE -> block;
        };
    }

    private String base64(byte[][] parts) {
        if (compressor == Compressor.NONE) {
            byte[] all = new byte[parts[0].length + parts[1].length];
            System.arraycopy(parts[0], 0, all, 0, parts[0].length);
            System.arraycopy(parts[1], 0, all, parts[0].length, parts[1].length);
            return Base64.getEncoder().encodeToString(all);
        }
        return Base64.getEncoder().encodeToString(parts[0]) + Base64.getEncoder().encodeToString(parts[1]);
    }

    public Path write(Path file) throws IOException {
        Files.write(file, bytes());
        return file;
    }

    public byte[] bytes() throws IOException {
        StringBuilder x = new StringBuilder();
        x.append("<?xml version=\"1.0\"?>\n<VTKFile type=\"").append(vtkType).append("\" version=\"1.0\" byte_order=\"")
                .append(order == ByteOrder.BIG_ENDIAN ? "BigEndian" : "LittleEndian").append("\" header_type=\"")
                .append(uint64 ? "UInt64" : "UInt32").append('"');
        if (compressor != Compressor.NONE) {
            x.append(" compressor=\"").append(switch (compressor) {
                case ZLIB -> "vtkZLibDataCompressor";
                case LZ4 -> "vtkLZ4DataCompressor";
                case LZMA -> "vtkLZMADataCompressor";
                case NONE -> "";
            }).append('"');
        }
        x.append(">\n  <").append(vtkType).append(" WholeExtent=\"").append(join(extent)).append("\" Origin=\"").append(join(origin))
                .append("\" Spacing=\"").append(join(spacing)).append('"');
        if (direction != null) {
            x.append(" Direction=\"").append(join(direction)).append('"');
        }
        x.append(">\n    <Piece Extent=\"").append(join(extent)).append("\">\n      <PointData>\n");
        ByteArrayOutputStream appended = new ByteArrayOutputStream();
        for (Array a : arrays) {
            x.append("        <DataArray type=\"").append(typeName(a.type)).append("\" Name=\"").append(a.name).append('"');
            if (a.components > 1) {
                x.append(" NumberOfComponents=\"").append(a.components).append('"');
            }
            switch (encoding) {
                case ASCII -> {
                    x.append(" format=\"ascii\">\n          ");
                    for (int i = 0; i < a.values.length; i++) {
                        x.append(a.type.isIntegral() ? Long.toString((long) a.values[i]) : Double.toString(a.values[i]));
                        x.append(i % 6 == 5 ? "\n          " : " ");
                    }
                    x.append("\n        </DataArray>\n");
                }
                case BINARY -> x.append(" format=\"binary\">\n          ").append(base64(binary(a))).append("\n        </DataArray>\n");
                case APPENDED_RAW, APPENDED_BASE64 -> {
                    x.append(" format=\"appended\" offset=\"").append(appended.size()).append("\"/>\n");
                    byte[][] parts = binary(a);
                    if (encoding == Encoding.APPENDED_RAW) {
                        appended.write(parts[0]);
                        appended.write(parts[1]);
                    } else {
                        appended.write(base64(parts).getBytes(StandardCharsets.US_ASCII));
                    }
                }
            }
        }
        x.append("      </PointData>\n      <CellData>\n      </CellData>\n    </Piece>\n  </").append(vtkType).append(">\n");
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.write(x.toString().getBytes(StandardCharsets.US_ASCII));
        if (encoding == Encoding.APPENDED_RAW || encoding == Encoding.APPENDED_BASE64) {
            out.write(("  <AppendedData encoding=\"" + (encoding == Encoding.APPENDED_RAW ? "raw" : "base64") + "\">\n   _")
                    .getBytes(StandardCharsets.US_ASCII));
            out.write(appended.toByteArray());
            out.write("\n  </AppendedData>\n".getBytes(StandardCharsets.US_ASCII));
        }
        out.write("</VTKFile>\n".getBytes(StandardCharsets.US_ASCII));
        return out.toByteArray();
    }

    private static String join(long[] v) {
        StringBuilder b = new StringBuilder();
        for (long d : v) {
            b.append(b.length() > 0 ? " " : "").append(d);
        }
        return b.toString();
    }

    private static String join(double[] v) {
        StringBuilder b = new StringBuilder();
        for (double d : v) {
            b.append(b.length() > 0 ? " " : "").append(String.format(Locale.ROOT, "%s", d));
        }
        return b.toString();
    }
}
