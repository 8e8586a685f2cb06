package volvis.io;

import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.IllegalFormatException;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.zip.Inflater;
import java.util.zip.InflaterInputStream;
import volvis.io.DataStreams.Segment;
import volvis.volume.DataType;
import volvis.volume.Grid;
import volvis.volume.Volume;

/**
 * Reads MetaImage (ITK's MetaIO) files: {@code .mha} (header and data in one file) and {@code .mhd}
 * with the data elsewhere. The header is {@code Key = Value} lines ending with
 * {@code ElementDataFile}, which is {@code LOCAL} (the data follow that line), a file name (relative
 * to the header's folder), {@code LIST [kD]} (one file per slice, named on the lines that follow) or
 * a pattern {@code name%03d.raw min max step [kD]}.
 *
 * <p>Read: {@code NDims} 3, or 4 (the fourth axis is time: step t at {@code Offset[3] + t
 * ElementSpacing[3]}, or t without a positive fourth spacing); {@code DimSize};
 * {@code ElementSpacing} (else {@code ElementSize}, else 1); {@code Offset} (or {@code Position},
 * {@code Origin}); {@code TransformMatrix} (or {@code Rotation}, {@code Orientation}); the element
 * types MET_UCHAR to MET_DOUBLE, where MET_LONG and MET_ULONG are 4 bytes as in MetaIO's
 * {@code MET_ValueTypeSize} (MET_LONG_LONG is the 8-byte type); {@code ElementNumberOfChannels}
 * (interleaved, offered as {@code MetaImage:c} and {@code MetaImage:magnitude}); the byte order
 * from {@code BinaryDataByteOrderMSB} or {@code ElementByteOrderMSB} (little endian by default);
 * zlib {@code CompressedData} with or without {@code CompressedDataSize}; {@code HeaderSize}, -1
 * meaning the data end the file. Ignored: {@code CenterOfRotation}, {@code AnatomicalOrientation}
 * and the other bookkeeping keys. Refused: ASCII data ({@code BinaryData = False}), compressed
 * slice lists, other object types.
 *
 * <p>Geometry: the nine numbers of {@code TransformMatrix} are read as ITK's MetaImageIO reads them:
 * numbers {@code 3a .. 3a+2} are the world direction of grid axis a (column a of the direction
 * matrix; ITK's {@code SetDirection(a, ...)}). World is the file's space as written, ITK's LPS for
 * medical images: no conversion to RAS, so a MetaImage and a NIfTI of one scan differ by the sign
 * of x and y.
 */
public final class MetaImageReader {
    /** The field's name, as VTK's vtkMetaImageReader gives it. */
    static final String FIELD = "MetaImage";
    /** A header (with its slice list) must end within this many bytes. */
    static final int MAX_HEADER_BYTES = 4 << 20;
    static final int MAX_CHANNELS = 1 << 10;
    static final long MAX_STEPS = 1 << 20;
    /** A slice pattern naming more files than this is corrupt (the names alone would fill the heap). */
    static final long MAX_SLICE_FILES = 1 << 20;

    private static final Set<String> KEYS = Set.of("objecttype", "objectsubtype", "ndims", "comment", "name", "id",
            "parentid", "transformtype", "compresseddata", "compresseddatasize", "binarydata", "binarydatabyteordermsb",
            "elementbyteordermsb", "color", "position", "offset", "origin", "orientation", "rotation", "transformmatrix",
            "centerofrotation", "anatomicalorientation", "distanceunits", "elementspacing", "elementsize", "dimsize",
            "headersize", "modality", "sequenceid", "elementmin", "elementmax", "elementnumberofchannels", "elementtype",
            "elementdatafile", "acquisitiondate");

    private MetaImageReader() {
    }

    /** True if {@code head} starts (after blank space) with a MetaIO key and '=', such as {@code ObjectType = Image}. */
    static boolean looksLikeMetaImage(byte[] head) {
        int i = 0;
        int n = Math.min(head.length, 256);
        while (i < n && Character.isWhitespace(head[i])) {
            i++;
        }
        int k = i;
        while (i < n && (Character.isLetterOrDigit(head[i]) || head[i] == '_')) {
            i++;
        }
        String key = new String(head, k, i - k, StandardCharsets.ISO_8859_1).toLowerCase(Locale.ROOT);
        while (i < n && (head[i] == ' ' || head[i] == '\t')) {
            i++;
        }
        return i < n && head[i] == '=' && KEYS.contains(key);
    }

    /** Opens {@code file} (.mha or .mhd), reading its header (and checking its data files) only. */
    public static Dataset open(Path file) throws IOException {
        try {
            return openHeader(file);
        } catch (IOException | RuntimeException e) {
            throw naming(file, DataStreams.fault(file, "zlib", e));
        }
    }

    /**
     * {@code e}, or where it names a data file of {@code header} instead (a separate .raw), the same fault under the
     * header's name, the file the user opened: "head.mhd: data file head.raw: truncated data ...".
     */
    private static IOException naming(Path header, IOException e) {
        if (e instanceof FileFormatException f && f.file() != null && !f.file().equals(header)) {
            return new FileFormatException(header, "data file " + f.getMessage(), f);
        }
        return e;
    }

    /** The header's keys (lower case) and the position after the ElementDataFile line. */
    private record Text(Map<String, String> keys, List<String> following, long dataStart) {
    }

    private static Text text(Path file) throws IOException {
        String notFile = VolumeIO.notAFile(file);
        if (notFile != null) {
            throw new FileFormatException(file, notFile);
        }
        byte[] b;
        try (InputStream in = Files.newInputStream(file)) {
            b = in.readNBytes(MAX_HEADER_BYTES);
        }
        if (!looksLikeMetaImage(b)) {
            throw new FileFormatException(file, "not a MetaImage file (the header must start with a key such as ObjectType or NDims and '=')");
        }
        Map<String, String> keys = new HashMap<>();
        int at = 0;
        while (at < b.length) {
            int end = at;
            while (end < b.length && b[end] != '\n') {
                end++;
            }
            String line = line(file, b, at, end);
            int next = Math.min(b.length, end + 1);
            at = next;
            if (line.isBlank()) {
                continue;
            }
            int eq = line.indexOf('=');
            if (eq < 0) {
                throw new FileFormatException(file, "header line without '=': '" + shorten(line) + "'");
            }
            String key = line.substring(0, eq).trim().toLowerCase(Locale.ROOT);
            keys.put(key, line.substring(eq + 1).trim());
            if (key.equals("elementdatafile")) {
                List<String> following = new ArrayList<>();
                // a slice list follows; it is parsed only if ElementDataFile says LIST
                if (keys.get(key).toUpperCase(Locale.ROOT).startsWith("LIST")) {
                    int p = next;
                    while (p < b.length) {
                        int e = p;
                        while (e < b.length && b[e] != '\n') {
                            e++;
                        }
                        String l = line(file, b, p, e).trim();
                        if (!l.isEmpty()) {
                            following.add(l);
                        }
                        p = e + 1;
                    }
                    if (b.length == MAX_HEADER_BYTES) {
                        throw new FileFormatException(file, "the slice list goes on past " + MAX_HEADER_BYTES + " bytes");
                    }
                }
                return new Text(keys, following, next);
            }
        }
        throw new FileFormatException(file, b.length == MAX_HEADER_BYTES
                ? "no ElementDataFile line within the first " + MAX_HEADER_BYTES + " bytes"
                : "truncated header: it ends without an ElementDataFile line");
    }

    private static String line(Path file, byte[] b, int from, int to) throws FileFormatException {
        for (int i = from; i < to; i++) {
            int c = b[i] & 0xFF;
            if (c < 0x20 && c != '\t' && c != '\r') {
                throw new FileFormatException(file, "not a MetaImage header: binary bytes before the ElementDataFile line");
            }
        }
        return new String(b, from, to - from, StandardCharsets.ISO_8859_1).replace("\r", "");
    }

    private static String shorten(String s) {
        return s.length() > 60 ? s.substring(0, 60) + "..." : s;
    }

    private record Header(Grid grid, double[] times, DataType type, int channels, ByteOrder order, boolean compressed,
                          long stepBytes, List<Segment> data) {
    }

    private static Dataset openHeader(Path file) throws IOException {
        Text t = text(file);
        Map<String, String> k = t.keys();
        String objectType = k.get("objecttype");
        if (objectType != null && !objectType.equalsIgnoreCase("Image")) {
            throw new FileFormatException(file, "ObjectType = " + objectType + " is not an image");
        }
        String binary = k.get("binarydata");
        if (binary != null && !bool(file, "BinaryData", binary)) {
            throw new FileFormatException(file, "BinaryData = False (samples as text) is not supported");
        }
        long ndims = integer(file, "NDims", required(file, k, "ndims", "NDims"));
        int nd = (int) Math.max(-1, Math.min(ndims, 99));
        if (nd < 2) {
            throw new FileFormatException(file, "NDims = " + ndims + ": " + ndims + "D images are not supported (2D as a sheet, 3D, or 4D for"
                    + " time steps)");
        }
        if (nd > 4) {
            throw new FileFormatException(file, "NDims = " + ndims + " is not supported (3D, or 4D for time steps)");
        }
        long[] size = integers(file, "DimSize", required(file, k, "dimsize", "DimSize"), nd);
        for (int a = 0; a < nd; a++) {
            if (size[a] > Integer.MAX_VALUE) {
                throw new FileFormatException(file, "DimSize " + (a + 1) + " = " + size[a] + " is too large");
            }
        }
        // a 2D image is a sheet one voxel thick along z (spacing 1, at z = 0, its 2 x 2 matrix in the x-y plane)
        int[] dims = {(int) size[0], (int) size[1], nd > 2 ? (int) size[2] : 1};
        FieldDecoder.voxelCount(file, dims[0], dims[1], dims[2]);
        long steps = nd == 4 ? size[3] : 1;
        if (steps < 1 || steps > MAX_STEPS) {
            throw new FileFormatException(file, "DimSize 4 = " + steps + " time steps is out of range (1 to " + MAX_STEPS + ")");
        }
        String sp = k.containsKey("elementspacing") ? "elementspacing" : k.containsKey("elementsize") ? "elementsize" : null;
        double[] spacing = sp != null ? numbers(file, sp.equals("elementspacing") ? "ElementSpacing" : "ElementSize", k.get(sp), nd)
                : new double[] {1, 1, 1, 0};
        if (spacing.length == 2) {
            spacing = new double[] {spacing[0], spacing[1], 1};
        }
        for (int a = 0; a < 3; a++) {
            if (!(spacing[a] > 0)) {
                throw new FileFormatException(file, (sp.equals("elementspacing") ? "ElementSpacing" : "ElementSize") + " " + (a + 1)
                        + " = " + spacing[a] + " must be positive");
            }
        }
        String off = first(k, "offset", "position", "origin");
        double[] origin = off != null ? numbers(file, "Offset", k.get(off), nd) : new double[nd];
        if (origin.length == 2) {
            origin = new double[] {origin[0], origin[1], 0};
        }
        String rot = first(k, "transformmatrix", "rotation", "orientation");
        double[] m = rot != null ? numbers(file, "TransformMatrix", k.get(rot), nd * nd) : null;
        double[] linear = new double[9];
        for (int a = 0; a < 3; a++) {
            for (int r = 0; r < 3; r++) {
                // ITK's MetaImageIO: numbers a*N .. a*N+2 are the direction of axis a, a column of D
                double d = m != null && a < nd && r < nd ? m[a * nd + r] : (a == r ? 1 : 0);
                linear[3 * r + a] = d * spacing[a];
            }
        }
        Grid grid;
        try {
            grid = Grid.fromAffine(dims, linear, new double[] {origin[0], origin[1], origin[2]});
        } catch (IllegalArgumentException e) {
            throw new FileFormatException(file, "TransformMatrix: " + e.getMessage(), e);
        }
        double[] times = new double[(int) steps];
        boolean timed = nd == 4 && spacing[3] > 0 && Double.isFinite(spacing[3]);
        for (int s = 0; s < steps; s++) {
            times[s] = timed ? origin[3] + s * spacing[3] : s;
        }
        DataType type = elementType(file, required(file, k, "elementtype", "ElementType"));
        long channels = k.containsKey("elementnumberofchannels") ? integer(file, "ElementNumberOfChannels", k.get("elementnumberofchannels")) : 1;
        if (channels < 1 || channels > MAX_CHANNELS) {
            throw new FileFormatException(file, "ElementNumberOfChannels = " + channels + " is out of range (1 to " + MAX_CHANNELS + ")");
        }
        String msb = first(k, "binarydatabyteordermsb", "elementbyteordermsb");
        ByteOrder order = msb != null && bool(file, msb.startsWith("binary") ? "BinaryDataByteOrderMSB" : "ElementByteOrderMSB", k.get(msb))
                ? ByteOrder.BIG_ENDIAN : ByteOrder.LITTLE_ENDIAN;
        boolean compressed = k.containsKey("compresseddata") && bool(file, "CompressedData", k.get("compresseddata"));
        long compressedSize = compressed && k.containsKey("compresseddatasize")
                ? integer(file, "CompressedDataSize", k.get("compresseddatasize")) : -1;
        long headerSize = k.containsKey("headersize") ? integer(file, "HeaderSize", k.get("headersize")) : 0;
        if (headerSize < -1) {
            throw new FileFormatException(file, "HeaderSize = " + headerSize + " must be -1 or at least 0");
        }
        long stepBytes;
        long totalBytes;
        try {
            stepBytes = Math.multiplyExact(Math.multiplyExact((long) dims[0] * dims[1] * dims[2], channels), type.bytesPerSample());
            totalBytes = Math.multiplyExact(stepBytes, steps);
        } catch (ArithmeticException e) {
            throw new FileFormatException(file, "DimSize " + k.get("dimsize") + " gives more bytes than a file can hold");
        }
        List<Segment> data = segments(file, t, k.get("elementdatafile"), nd, size, channels * type.bytesPerSample(), totalBytes,
                compressed, compressedSize, headerSize);
        // ITK writes its images in LPS; a file that states its anatomical orientation means that frame
        return Dataset.withAnatomicalFrame(new MetaImageDataset(file, new Header(grid, times, type, (int) channels, order, compressed,
                stepBytes, data)), k.containsKey("anatomicalorientation") ? "LPS" : null);
    }

    /** Where the samples are: the file ranges that hold them in order (for compressed data, the one compressed range). */
    private static List<Segment> segments(Path file, Text t, String edf, int nd, long[] size, long elementBytes, long totalBytes,
                                          boolean compressed, long compressedSize, long headerSize) throws IOException {
        String[] tok = edf.trim().split("\\s+");
        boolean list = tok[0].equalsIgnoreCase("LIST");
        boolean pattern = !list && tok.length >= 3 && tok[0].contains("%");
        if (!list && !pattern) {
            Path data = edf.equalsIgnoreCase("LOCAL") ? file : resolve(file, edf);
            long fileSize = Files.size(data);
            long bytes = compressed ? compressedSize : totalBytes;
            long start;
            if (headerSize == -1) {
                if (bytes < 0) {
                    throw new FileFormatException(file, "HeaderSize = -1 with CompressedData needs CompressedDataSize");
                }
                start = fileSize - bytes;
                if (start < 0) {
                    throw new FileFormatException(data, truncated(compressed, bytes, 0, fileSize));
                }
            } else {
                start = headerSize > 0 ? headerSize : data == file ? t.dataStart() : 0;
            }
            if (bytes < 0) {
                // CompressedData without CompressedDataSize: the compressed stream runs to the end of the file
                bytes = Math.max(0, fileSize - start);
            }
            if (start + bytes > fileSize) {
                throw new FileFormatException(data, truncated(compressed, bytes, start, Math.max(0, fileSize - start)));
            }
            return List.of(new Segment(data, start, bytes));
        }
        if (compressed) {
            throw new FileFormatException(file, "CompressedData with a list of slice files is not supported");
        }
        // the files each hold the first k axes: k defaults to all but the last
        int k = nd - 1;
        int last = tok.length - 1;
        if (tok.length > (list ? 1 : 3) && tok[last].toUpperCase(Locale.ROOT).matches("[0-9]+D")) {
            String digits = tok[last].substring(0, tok[last].length() - 1);
            // more digits than an int holds are no dimension count either
            k = digits.length() > 9 ? Integer.MAX_VALUE : Integer.parseInt(digits);
            last--;
            if (k < 1 || k > nd) {
                throw new FileFormatException(file, "ElementDataFile " + tok[last + 1] + ": files of " + k + " dimensions in an image of " + nd);
            }
        }
        long perFile = elementBytes;
        long count = 1;
        for (int a = 0; a < nd; a++) {
            if (a < k) {
                perFile *= size[a];
            } else {
                count *= size[a];
            }
        }
        List<String> names;
        if (list) {
            names = t.following();
            if (names.size() < count) {
                throw new FileFormatException(file, "truncated header: the slice list names " + names.size() + " files, the image needs " + count);
            }
            names = names.subList(0, (int) count);
        } else {
            if (last < 3) {
                throw new FileFormatException(file, "ElementDataFile pattern needs 'pattern min max step': '" + edf + "'");
            }
            long min = integer(file, "ElementDataFile min", tok[last - 2]);
            long max = integer(file, "ElementDataFile max", tok[last - 1]);
            long step = integer(file, "ElementDataFile step", tok[last]);
            if (count > MAX_SLICE_FILES) {
                throw new FileFormatException(file, "ElementDataFile pattern would name " + count + " files, more than " + MAX_SLICE_FILES);
            }
            if (step == 0 || (max - min) / step + 1 != count || (max - min) % step != 0) {
                throw new FileFormatException(file, "ElementDataFile pattern " + min + " to " + max + " by " + step
                        + " does not name the " + count + " files the image needs");
            }
            String fmt = String.join(" ", java.util.Arrays.copyOfRange(tok, 0, last - 2));
            names = new ArrayList<>();
            for (long i = 0; i < count; i++) {
                try {
                    names.add(String.format(Locale.ROOT, fmt, min + i * step));
                } catch (IllegalFormatException e) {
                    throw new FileFormatException(file, "ElementDataFile pattern '" + fmt + "' is not a printf pattern for one number", e);
                }
            }
        }
        List<Segment> out = new ArrayList<>();
        for (String name : names) {
            Path data = resolve(file, name);
            long fileSize = Files.size(data);
            long start = headerSize == -1 ? fileSize - perFile : headerSize;
            if (start < 0 || start + perFile > fileSize) {
                throw new FileFormatException(data, truncated(false, perFile, Math.max(0, start), Math.max(0, fileSize - Math.max(0, start))));
            }
            out.add(new Segment(data, start, perFile));
        }
        return out;
    }

    private static String truncated(boolean compressed, long bytes, long from, long found) {
        return String.format(Locale.ROOT, "truncated data: %s %d bytes from offset %d, found %d",
                compressed ? "CompressedDataSize says" : "the header needs", bytes, from, found);
    }

    private static Path resolve(Path header, String name) throws FileFormatException {
        Path p;
        try {
            Path dir = header.toAbsolutePath().getParent();
            p = dir.resolve(name);
        } catch (InvalidPathException e) {
            throw new FileFormatException(header, "ElementDataFile '" + name + "' is not a file name", e);
        }
        if (!Files.isRegularFile(p)) {
            throw new FileFormatException(header, Files.exists(p) ? "data file '" + name + "' (ElementDataFile, " + p + ") " + VolumeIO.notAFile(p)
                    : "missing data file '" + name + "' (ElementDataFile), looked for " + p);
        }
        return p;
    }

    private static String first(Map<String, String> k, String... keys) {
        for (String key : keys) {
            if (k.containsKey(key)) {
                return key;
            }
        }
        return null;
    }

    private static String required(Path file, Map<String, String> k, String key, String name) throws FileFormatException {
        String v = k.get(key);
        if (v == null || v.isEmpty()) {
            throw new FileFormatException(file, "missing " + name);
        }
        return v;
    }

    private static boolean bool(Path file, String key, String v) throws FileFormatException {
        if (v.equalsIgnoreCase("true") || v.equals("1")) {
            return true;
        }
        if (v.equalsIgnoreCase("false") || v.equals("0")) {
            return false;
        }
        throw new FileFormatException(file, key + " = " + v + " is not True or False");
    }

    private static long integer(Path file, String key, String v) throws FileFormatException {
        try {
            return Long.parseLong(v.trim());
        } catch (NumberFormatException e) {
            throw new FileFormatException(file, key + " = " + v + " is not a whole number");
        }
    }

    private static long[] integers(Path file, String key, String v, int n) throws FileFormatException {
        String[] t = v.trim().split("\\s+");
        if (t.length < n) {
            throw new FileFormatException(file, key + " needs " + n + " numbers: '" + shorten(v) + "'");
        }
        long[] r = new long[n];
        for (int i = 0; i < n; i++) {
            r[i] = integer(file, key, t[i]);
        }
        return r;
    }

    private static double[] numbers(Path file, String key, String v, int n) throws FileFormatException {
        String[] t = v.trim().split("\\s+");
        if (t.length < n) {
            throw new FileFormatException(file, key + " needs " + n + " numbers: '" + shorten(v) + "'");
        }
        double[] r = new double[n];
        for (int i = 0; i < n; i++) {
            try {
                r[i] = Double.parseDouble(t[i]);
            } catch (NumberFormatException e) {
                throw new FileFormatException(file, key + " has a value that is not a number: '" + t[i] + "'");
            }
            if (!Double.isFinite(r[i])) {
                throw new FileFormatException(file, key + " has a value that is not finite: '" + t[i] + "'");
            }
        }
        return r;
    }

    private static DataType elementType(Path file, String v) throws FileFormatException {
        String s = v.toUpperCase(Locale.ROOT);
        String base = s.endsWith("_ARRAY") ? s.substring(0, s.length() - 6) : s;
        DataType t = switch (base) {
            case "MET_UCHAR" -> DataType.BYTE;
            case "MET_CHAR" -> DataType.CHAR;
            case "MET_SHORT" -> DataType.SHORT;
            case "MET_USHORT" -> DataType.USHORT;
            // MetaIO's MET_ValueTypeSize gives MET_LONG and MET_ULONG 4 bytes
            case "MET_INT", "MET_LONG" -> DataType.INT;
            case "MET_UINT", "MET_ULONG" -> DataType.UINT;
            case "MET_LONG_LONG" -> DataType.LONG;
            case "MET_ULONG_LONG" -> DataType.ULONG;
            case "MET_FLOAT" -> DataType.FLOAT;
            case "MET_DOUBLE" -> DataType.DOUBLE;
            default -> null;
        };
        if (t == null) {
            throw new FileFormatException(file, "unknown ElementType '" + v + "' (known: MET_UCHAR, MET_CHAR, MET_SHORT, MET_USHORT,"
                    + " MET_INT, MET_UINT, MET_LONG, MET_ULONG, MET_LONG_LONG, MET_ULONG_LONG, MET_FLOAT, MET_DOUBLE)");
        }
        return t;
    }

    private static final class MetaImageDataset implements Dataset {
        private final Path file;
        private final Header h;
        private final List<FieldInfo> fields;

        MetaImageDataset(Path file, Header h) {
            this.file = file;
            this.h = h;
            this.fields = FieldInfo.offered(FIELD, h.type(), h.channels());
        }

        @Override
        public Path file() {
            return file;
        }

        @Override
        public String format() {
            return "metaimage";
        }

        @Override
        public Grid grid() {
            return h.grid();
        }

        @Override
        public List<FieldInfo> fields() {
            return fields;
        }

        @Override
        public double[] times() {
            return h.times().clone();
        }

        @Override
        public Volume read(String field, int step, LoadProgress progress) throws IOException {
            FieldInfo f = field(field);
            if (f == null) {
                throw new FileFormatException(file, "has no field '" + field + "' (fields: "
                        + String.join(", ", fields.stream().map(FieldInfo::name).toList()) + ")");
            }
            if (step < 0 || step >= h.times().length) {
                throw new FileFormatException(file, "has " + h.times().length + " time step" + (h.times().length == 1 ? "" : "s")
                        + ", not step " + step);
            }
            Path where = h.data().get(0).file();
            try (InputStream in = open(step)) {
                return FieldDecoder.read(where, h.grid(), f, h.type(), h.order(), in, progress);
            } catch (IOException | RuntimeException e) {
                throw naming(file, DataStreams.fault(where, "zlib", e));
            }
        }

        private InputStream open(int step) throws IOException {
            long from = step * h.stepBytes();
            if (h.compressed()) {
                InputStream in = DataStreams.endAtEof(new InflaterInputStream(
                        new BufferedInputStream(DataStreams.concatenate(h.data()), 1 << 16), new Inflater(), 1 << 16) {
                    @Override
                    public void close() throws IOException {
                        inf.end();
                        super.close();
                    }
                });
                long skipped = DataStreams.skip(in, from);
                if (skipped < from) {
                    in.close();
                    throw new FileFormatException(h.data().get(0).file(), String.format(Locale.ROOT,
                            "truncated data: step %d starts at byte %d of the inflated data, which end at byte %d", step, from, skipped));
                }
                return in;
            }
            return DataStreams.concatenate(range(h.data(), from, h.stepBytes()));
        }
    }

    /** The parts of {@code segments} (one stream end to end) that cover bytes [from, from + length). */
    private static List<Segment> range(List<Segment> segments, long from, long length) {
        List<Segment> out = new ArrayList<>();
        long at = 0;
        long end = from + length;
        for (Segment s : segments) {
            long s0 = Math.max(from, at);
            long s1 = Math.min(end, at + s.length());
            if (s0 < s1) {
                out.add(new Segment(s.file(), s.start() + (s0 - at), s1 - s0));
            }
            at += s.length();
            if (at >= end) {
                break;
            }
        }
        return out;
    }
}
