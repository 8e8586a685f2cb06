package volvis.io;

import java.io.IOException;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import volvis.volume.DataType;
import volvis.volume.Grid;
import volvis.volume.MemoryBudget;
import volvis.volume.Volume;

/**
 * Reads AVS field files ({@code .fld}) as the course framework writes them: a first line
 * {@code # AVS field file}, {@code key=value} lines with {@code #} comments, two form feeds
 * (0x0C 0x0C), then the samples, little-endian, x fastest. Only uniform 3D scalar fields.
 */
public final class AvsReader {
    /** The header must end within this many bytes; a larger one is not an AVS header. */
    static final int MAX_HEADER_BYTES = 64 * 1024;
    static final String MAGIC = "# AVS";

    private AvsReader() {
    }

    /** True if {@code head}, the first bytes of a file, start like an AVS field file. */
    static boolean looksLikeAvs(byte[] head) {
        return new String(head, 0, Math.min(head.length, MAGIC.length()), StandardCharsets.ISO_8859_1)
                .equals(MAGIC);
    }

    /** Opens {@code file}, reading its header only: a dataset of one field and one step. */
    public static Dataset open(Path file) throws IOException {
        Header h;
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.READ)) {
            h = header(file, ch);
        }
        Grid grid;
        try {
            grid = Grid.of(h.dims, h.spacing, h.origin);
        } catch (IllegalArgumentException e) {
            throw new FileFormatException(file, e.getMessage(), e);
        }
        String name = name(file, h);
        List<FieldInfo> fields = List.of(FieldInfo.scalar(name, h.type));
        return new Dataset() {
            @Override
            public Path file() {
                return file;
            }

            @Override
            public String format() {
                return "avs";
            }

            @Override
            public Grid grid() {
                return grid;
            }

            @Override
            public List<FieldInfo> fields() {
                return fields;
            }

            @Override
            public double[] times() {
                return new double[] {0};
            }

            @Override
            public Volume read(String field, int step, LoadProgress progress) throws IOException {
                if (!name.equals(field) || step != 0) {
                    throw new FileFormatException(file, "has one field '" + name + "' and one step, not '" + field + "' at step " + step);
                }
                return AvsReader.read(file, progress);
            }
        };
    }

    private static String name(Path file, Header h) {
        return h.label != null && !h.label.isBlank() ? h.label : baseName(file);
    }

    private static Header header(Path file, FileChannel ch) throws IOException {
        long size = ch.size();
        if (size == 0) {
            throw new FileFormatException(file, "empty file");
        }
        byte[] head = new byte[(int) Math.min(size, MAX_HEADER_BYTES)];
        java.nio.ByteBuffer hb = java.nio.ByteBuffer.wrap(head);
        while (hb.hasRemaining() && ch.read(hb) >= 0) {
            // fill the header buffer
        }
        if (!looksLikeAvs(head)) {
            throw new FileFormatException(file, "not an AVS field file (the first line must be '# AVS field file')");
        }
        int cut = indexOfFormFeeds(head, hb.position());
        if (cut < 0) {
            throw new FileFormatException(file, "no form feeds (0x0C 0x0C) end the header within the first "
                    + Math.min(size, MAX_HEADER_BYTES) + " bytes");
        }
        Header h = parseHeader(file, new String(head, 0, cut, StandardCharsets.ISO_8859_1));
        return new Header(h.dims, h.type, h.order, h.spacing, h.origin, h.label, cut + 2);
    }

    public static Volume read(Path file, LoadProgress progress) throws IOException {
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.READ)) {
            long size = ch.size();
            Header h = header(file, ch);
            long cut = h.dataStart - 2;
            long n = (long) h.dims[0] * h.dims[1] * h.dims[2];
            long expected = n * h.type.bytesPerSample();
            long found = size - (cut + 2);
            if (found < expected) {
                throw new FileFormatException(file, String.format(Locale.ROOT,
                        "truncated data: %d x %d x %d %s samples need %d bytes, found %d",
                        h.dims[0], h.dims[1], h.dims[2], h.type.label(), expected, found));
            }
            Grid grid;
            try {
                grid = Grid.of(h.dims, h.spacing, h.origin);
            } catch (IllegalArgumentException e) {
                throw new FileFormatException(file, e.getMessage(), e);
            }
            float[] values = FieldDecoder.allocate(file, grid);
            ch.position(cut + 2);
            long got = SampleDecoder.decode(ch, h.type, h.order, values, progress);
            if (got < expected) {
                throw new FileFormatException(file, "truncated data: expected " + expected + " bytes, found " + got);
            }
            String name = name(file, h);
            try {
                return new Volume(name, h.type, grid, values);
            } catch (IllegalArgumentException e) {
                throw new FileFormatException(file, e.getMessage(), e);
            }
        }
    }

    private static String baseName(Path file) {
        String s = file.getFileName().toString();
        int dot = s.lastIndexOf('.');
        return dot > 0 ? s.substring(0, dot) : s;
    }

    private static int indexOfFormFeeds(byte[] b, int len) {
        for (int i = 0; i + 1 < len; i++) {
            if (b[i] == 0x0C && b[i + 1] == 0x0C) {
                return i;
            }
        }
        return -1;
    }

    private record Header(int[] dims, DataType type, ByteOrder order, double[] spacing, double[] origin, String label, long dataStart) {
    }

    private static Header parseHeader(Path file, String text) throws FileFormatException {
        Map<String, String> kv = new HashMap<>();
        for (String line : text.split("\r?\n")) {
            int hash = line.indexOf('#');
            String body = (hash >= 0 ? line.substring(0, hash) : line).trim();
            if (body.isEmpty()) {
                continue;
            }
            int eq = body.indexOf('=');
            if (eq < 0) {
                throw new FileFormatException(file, "header line without '=': '" + body + "'");
            }
            kv.put(body.substring(0, eq).trim().toLowerCase(Locale.ROOT), body.substring(eq + 1).trim());
        }
        String ndim = kv.get("ndim");
        if (ndim == null) {
            throw new FileFormatException(file, "missing ndim");
        }
        if (!ndim.equals("3")) {
            throw new FileFormatException(file, "ndim=" + ndim + " is not supported (only 3)");
        }
        int[] dims = new int[3];
        for (int a = 0; a < 3; a++) {
            String key = "dim" + (a + 1);
            String s = kv.get(key);
            if (s == null) {
                throw new FileFormatException(file, "missing " + key);
            }
            long d;
            try {
                d = Long.parseLong(s);
            } catch (NumberFormatException e) {
                throw new FileFormatException(file, key + "=" + s + " is not a whole number");
            }
            if (d <= 0) {
                throw new FileFormatException(file, key + "=" + s + " must be positive");
            }
            if (d > Integer.MAX_VALUE) {
                throw new FileFormatException(file, key + "=" + s + " is too large");
            }
            dims[a] = (int) d;
        }
        long n;
        try {
            n = Math.multiplyExact(Math.multiplyExact((long) dims[0], dims[1]), dims[2]);
        } catch (ArithmeticException e) {
            n = Long.MAX_VALUE;
        }
        if (n > MemoryBudget.MAX_ARRAY_LENGTH) {
            throw new FileFormatException(file, String.format(Locale.ROOT,
                    "dims %d x %d x %d give more voxels than a volume can hold (at most %d)",
                    dims[0], dims[1], dims[2], MemoryBudget.MAX_ARRAY_LENGTH));
        }
        String nspace = kv.get("nspace");
        if (nspace != null && !nspace.equals("3")) {
            throw new FileFormatException(file, "nspace=" + nspace + " is not supported (only 3)");
        }
        String veclen = kv.getOrDefault("veclen", "1");
        if (!veclen.equals("1")) {
            throw new FileFormatException(file, "veclen=" + veclen + " is not supported (only scalar fields, veclen=1)");
        }
        String data = kv.get("data");
        if (data == null) {
            throw new FileFormatException(file, "missing data type (data=byte|short|ushort|int|float)");
        }
        String d = data.toLowerCase(Locale.ROOT);
        // AVS's own names too: integer and double, and the xdr_ types, which are big-endian (XDR); the rest little-endian,
        // as the course's files are
        ByteOrder order = d.startsWith("xdr_") ? ByteOrder.BIG_ENDIAN : ByteOrder.LITTLE_ENDIAN;
        String bare = d.startsWith("xdr_") ? d.substring(4) : d;
        DataType type = switch (bare) {
            case "integer" -> DataType.INT;
            case "double" -> DataType.DOUBLE;
            default -> DataType.fromLabel(bare);
        };
        if (type == null) {
            throw new FileFormatException(file, "unknown data type '" + data + "' (known: byte, short, ushort, int or integer, float,"
                    + " double, and xdr_ of these for big-endian data)");
        }
        String field = kv.getOrDefault("field", "uniform");
        if (!field.equals("uniform")) {
            throw new FileFormatException(file, "field=" + field + " is not supported (only uniform)");
        }
        double[] spacing = {1, 1, 1};
        double[] origin = {0, 0, 0};
        String minExt = kv.get("min_ext");
        String maxExt = kv.get("max_ext");
        if (minExt != null || maxExt != null) {
            if (minExt == null || maxExt == null) {
                throw new FileFormatException(file, "min_ext and max_ext must be given together");
            }
            double[] lo = parseTriple(file, "min_ext", minExt);
            double[] hi = parseTriple(file, "max_ext", maxExt);
            for (int a = 0; a < 3; a++) {
                origin[a] = lo[a];
                if (dims[a] > 1) {
                    spacing[a] = (hi[a] - lo[a]) / (dims[a] - 1);
                    if (!(spacing[a] > 0) || Double.isInfinite(spacing[a])) {
                        throw new FileFormatException(file, "max_ext must exceed min_ext along axis " + (a + 1)
                                + " by a finite amount");
                    }
                }
            }
        }
        return new Header(dims, type, order, spacing, origin, kv.get("label"), -1);
    }

    private static double[] parseTriple(Path file, String key, String s) throws FileFormatException {
        String[] parts = s.trim().split("\\s+");
        if (parts.length != 3) {
            throw new FileFormatException(file, key + " needs three numbers: '" + s + "'");
        }
        double[] r = new double[3];
        for (int a = 0; a < 3; a++) {
            try {
                r[a] = Double.parseDouble(parts[a]);
            } catch (NumberFormatException e) {
                throw new FileFormatException(file, key + " has a non-numeric value '" + parts[a] + "'");
            }
            if (!Double.isFinite(r[a])) {
                throw new FileFormatException(file, key + " has a non-finite value '" + parts[a] + "'");
            }
        }
        return r;
    }
}
