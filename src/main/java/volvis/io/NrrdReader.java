package volvis.io;

import java.io.BufferedInputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.io.InterruptedIOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.zip.GZIPInputStream;
import org.apache.commons.compress.compressors.bzip2.BZip2CompressorInputStream;
import volvis.volume.DataType;
import volvis.volume.Grid;
import volvis.volume.Volume;

/**
 * Reads NRRD files (teem.sourceforge.net/nrrd/format.html), magics NRRD0001 to NRRD0005, with an
 * attached header ({@code .nrrd}: the data follows the blank line that ends the header) or a detached
 * one ({@code .nhdr}: {@code data file:} names one file, a {@code LIST} of files, or a
 * {@code name%03d.raw min max step [subdim]} pattern, relative to the header's folder).
 *
 * <p>What it reads: dimension 3, or 4 where one axis is not spatial. That axis is found from
 * {@code kinds} (anything but domain/space) or from {@code none} in {@code space directions}; when
 * neither says, the first axis is taken as the non-spatial one, as VTK's reader does. A non-spatial
 * axis of kind {@code time}, or a last axis without a range kind, gives time steps (times from
 * {@code axis mins}/{@code spacings}/{@code axis maxs} if they give them, else the index); any other
 * gives components, offered one by one and as the magnitude. A non-spatial axis between spatial ones,
 * 1D, 2D and 5D or more are refused. Every type name of the spec except {@code block}; encodings raw,
 * gzip, bzip2, ascii and hex; {@code endian}; {@code line skip} and {@code byte skip} (-1 for raw:
 * the data are the file's last bytes), applied to each data file, the line skip before
 * decompression and the byte skip after.
 *
 * <p>Geometry: {@code space directions} (column a of the world-from-index matrix is axis a's vector)
 * and {@code space origin} when given, else {@code spacings} and {@code axis mins}, placed as teem places
 * them: an axis holds n cells, each sample at its cell's centre (half a spacing in from the axis's min),
 * or n nodes, the first at the min, where {@code centers} says {@code node}. An axis without a spacing
 * but with {@code axis mins} and {@code axis maxs} has its spacing from that span.
 * Any other axis has spacing 1. The world frame is the file's own space as written: there is no conversion
 * between LPS and RAS, so two files in different spaces do not line up. Sheared directions are made
 * orthogonal as {@link Grid#fromAffine} describes. Only {@code space dimension} 3 is read.
 *
 * <p>Field identifiers and descriptors are matched without regard to case and to the spaces in
 * them ({@code data file} and {@code datafile}); unknown fields and {@code key:=value} pairs are
 * ignored. The field is named by {@code content:}, else "ImageFile" (detached) or "ImageScalars"
 * (attached), the names VTK's reader gives.
 *
 * <p>Every fault is a one-line {@link FileFormatException} naming the header file; a cancelled load
 * may end in an {@link InterruptedIOException}.
 */
public final class NrrdReader {
    /** A header longer than this is refused: it is no NRRD header, or one no tool writes. */
    static final int MAX_HEADER_BYTES = 1 << 20;
    /** Bounds on the non-spatial axis, so that a lying header cannot make the field or time lists huge. */
    static final int MAX_COMPONENTS = 1024;
    static final int MAX_STEPS = 1_000_000;
    static final int MAX_DATA_FILES = 1_000_000;
    private static final int MAX_ASCII_TOKEN = 128;

    private static final Map<String, DataType> TYPES = types();
    private static final Pattern DATA_FILE_FORMAT = Pattern.compile("(.*%.*?)\\s+(-?\\d+)\\s+(-?\\d+)\\s+(-?\\d+)(?:\\s+(\\d+))?");
    private static final Pattern CONVERSION = Pattern.compile("%([-0 +]*)(\\d*)[diu]");
    private static final Pattern VECTOR_OR_WORD = Pattern.compile("\\([^)]*\\)|\\S+");

    private NrrdReader() {
    }

    /** True if {@code head}, the first bytes of a file, start with a NRRD magic ("NRRD000" and a digit). */
    static boolean looksLikeNrrd(byte[] head) {
        if (head.length < 8) {
            return false;
        }
        String m = new String(head, 0, 8, StandardCharsets.ISO_8859_1);
        return m.startsWith("NRRD000") && Character.isDigit(m.charAt(7));
    }

    /** Opens {@code file}, reading its header (and checking that the data files exist): no samples are read. */
    public static Dataset open(Path file) throws IOException {
        try {
            RawHeader raw = readHeader(file);
            Layout layout = Layout.parse(file, raw);
            String space = raw.fields().get("space");
            String frame = space == null ? null : switch (space.trim().toLowerCase(Locale.ROOT)) {
                case "ras", "right-anterior-superior", "rast", "right-anterior-superior-time" -> "RAS";
                case "lps", "left-posterior-superior", "lpst", "left-posterior-superior-time" -> "LPS";
                case "las", "left-anterior-superior", "last", "left-anterior-superior-time" -> "LAS";
                default -> null;
            };
            return Dataset.withAnatomicalFrame(new NrrdDataset(file, layout), frame);
        } catch (FileFormatException | InterruptedIOException e) {
            throw e;
        } catch (IOException | RuntimeException e) {
            // a missing or unreadable header, a data file name that is no path on this system
            throw new FileFormatException(file, VolumeIO.cannotRead(file, e), e);
        }
    }

    /** " in DATA" where the samples are in another file than the header {@code file}; nothing where they follow it. */
    private static String in(Path file, Path data) {
        return data.equals(file) ? "" : " in " + data.getFileName();
    }

    // ---------------------------------------------------------------------------------------------
    // header text

    /** The header's field lines (lowercased identifiers without spaces), the LIST names, and where attached data start. */
    private record RawHeader(Map<String, String> fields, List<String> list, long dataStart, boolean endedAtEof) {
    }

    private static RawHeader readHeader(Path file) throws IOException {
        byte[] buf = new byte[8192];
        int len = 0;
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.READ)) {
            int lineStart = 0;
            int scanned = 0;
            List<String> lines = new ArrayList<>();
            boolean eof = false;
            long dataStart = -1;
            while (dataStart < 0) {
                int nl = indexOf(buf, scanned, len, (byte) '\n');
                if (nl < 0) {
                    scanned = len;
                    if (eof) {
                        if (lineStart < len) {
                            lines.add(line(buf, lineStart, len));
                        }
                        break;
                    }
                    if (len == MAX_HEADER_BYTES) {
                        throw new FileFormatException(file, "no blank line ends the header within its first "
                                + MAX_HEADER_BYTES + " bytes");
                    }
                    if (len == buf.length) {
                        buf = Arrays.copyOf(buf, Math.min(MAX_HEADER_BYTES, buf.length * 2));
                    }
                    int r = ch.read(ByteBuffer.wrap(buf, len, buf.length - len));
                    if (r < 0) {
                        eof = true;
                    } else {
                        len += r;
                    }
                    if (lines.isEmpty() && len >= 8 && !looksLikeNrrd(buf)) {
                        throw notNrrd(file);
                    }
                    continue;
                }
                String l = line(buf, lineStart, nl);
                lineStart = nl + 1;
                scanned = lineStart;
                if (l.isEmpty() && !lines.isEmpty()) {
                    dataStart = lineStart;
                } else {
                    lines.add(l);
                }
            }
            if (lines.isEmpty() || !looksLikeNrrd(lines.get(0).getBytes(StandardCharsets.ISO_8859_1))
                    || lines.get(0).trim().length() != 8) {
                throw notNrrd(file);
            }
            char version = lines.get(0).charAt(7);
            if (version < '1' || version > '5') {
                throw new FileFormatException(file, "magic " + lines.get(0).trim() + " is not a NRRD version this reader knows (NRRD0001 .. NRRD0005)");
            }
            return parseLines(file, lines, dataStart < 0 ? ch.size() : dataStart, dataStart < 0);
        }
    }

    private static FileFormatException notNrrd(Path file) {
        return new FileFormatException(file, "not a NRRD file (the first line must be a magic NRRD0001 .. NRRD0005)");
    }

    private static String line(byte[] b, int from, int to) {
        int end = to > from && b[to - 1] == '\r' ? to - 1 : to;
        return new String(b, from, end - from, StandardCharsets.ISO_8859_1);
    }

    private static int indexOf(byte[] b, int from, int to, byte v) {
        for (int i = from; i < to; i++) {
            if (b[i] == v) {
                return i;
            }
        }
        return -1;
    }

    private static RawHeader parseLines(Path file, List<String> lines, long dataStart, boolean eof) throws FileFormatException {
        Map<String, String> fields = new HashMap<>();
        List<String> list = null;
        for (int i = 1; i < lines.size(); i++) {
            String l = lines.get(i);
            if (list != null) {
                // after "data file: LIST" every line up to the end of the header names a data file
                if (!l.isBlank()) {
                    list.add(l.trim());
                }
                continue;
            }
            if (l.startsWith("#")) {
                continue;
            }
            int colon = l.indexOf(':');
            if (colon <= 0) {
                // no colon, or nothing before it: no field is named
                throw new FileFormatException(file, "header line " + (i + 1) + " is neither 'field: value' nor 'key:=value': '"
                        + abbreviate(l) + "'");
            }
            if (colon + 1 < l.length() && l.charAt(colon + 1) == '=') {
                continue;
            }
            String key = normalise(l.substring(0, colon));
            String value = l.substring(colon + 1).trim();
            if (fields.containsKey(key)) {
                throw new FileFormatException(file, "field '" + l.substring(0, colon).trim() + "' is given twice");
            }
            fields.put(key, value);
            if (key.equals("datafile")) {
                String[] w = value.split("\\s+");
                if (w[0].equals("LIST")) {
                    list = new ArrayList<>();
                }
            }
        }
        return new RawHeader(fields, list, dataStart, eof);
    }

    private static String normalise(String key) {
        return key.replace(" ", "").replace("\t", "").toLowerCase(Locale.ROOT);
    }

    private static String abbreviate(String s) {
        return s.length() > 60 ? s.substring(0, 60) + "..." : s;
    }

    // ---------------------------------------------------------------------------------------------
    // what the header means

    private enum Encoding {
        RAW("raw"), GZIP("gzip"), BZIP2("bzip2"), ASCII("ascii"), HEX("hex");

        final String label;

        Encoding(String label) {
            this.label = label;
        }

        boolean binaryOrder() {
            return this != ASCII;
        }
    }

    /** What the non-spatial axis of a 4D file holds. */
    private enum Role {
        NONE, COMPONENTS_FIRST, COMPONENTS_LAST, TIME_FIRST, TIME_LAST
    }

    /** One data file and where in it the data begin (before line and byte skips). */
    private record Piece(Path path, long start) {
    }

    /**
     * The array as the header describes it: a grid of n voxels times m along the non-spatial axis,
     * stored in pieces of {@code pieceBytes} each (after decoding).
     */
    private record Layout(Grid grid, DataType type, ByteOrder order, Encoding encoding, Role role, int extra,
                          double[] times, String name, List<Piece> pieces, long pieceBytes, long lineSkip, long byteSkip,
                          boolean attached) {
        long voxels() {
            return (long) grid.nx() * grid.ny() * grid.nz();
        }

        static Layout parse(Path file, RawHeader h) throws IOException {
            Map<String, String> f = h.fields();
            int dim = (int) parseLong(file, "dimension", required(file, f, "dimension"), 1, 16);
            if (dim == 2) {
                // a 2D image: a sheet one voxel thick along a third axis of its own
                f = asSheet(file, f);
                dim = 3;
            }
            if (dim < 3) {
                throw new FileFormatException(file, "dimension " + dim + " is not supported: VolVis shows 3D volumes (dimension 3, or 4 with one non-spatial axis)");
            }
            if (dim > 4) {
                throw new FileFormatException(file, "dimension " + dim + " is not supported (only 3, or 4 with one non-spatial axis)");
            }
            String typeName = required(file, f, "type");
            DataType type = TYPES.get(typeName.trim().toLowerCase(Locale.ROOT).replaceAll("\\s+", " "));
            if (type == null) {
                if (typeName.trim().equalsIgnoreCase("block")) {
                    throw new FileFormatException(file, "type block is not supported (opaque blocks are no volume samples)");
                }
                throw new FileFormatException(file, "unknown type '" + typeName + "'");
            }
            Encoding encoding = NrrdReader.encoding(file, required(file, f, "encoding"));
            ByteOrder order = ByteOrder.BIG_ENDIAN; // what the ascii decoder writes
            if (!encoding.binaryOrder()) {
                // the text gives numbers, not bytes: endian does not apply
            } else if (f.containsKey("endian")) {
                String e = f.get("endian").trim().toLowerCase(Locale.ROOT);
                order = switch (e) {
                    case "little" -> ByteOrder.LITTLE_ENDIAN;
                    case "big" -> ByteOrder.BIG_ENDIAN;
                    default -> throw new FileFormatException(file, "unknown endian '" + f.get("endian") + "' (little or big)");
                };
            } else if (type.bytesPerSample() > 1) {
                throw new FileFormatException(file, "missing endian (needed for " + typeName + " with " + encoding.label + " encoding)");
            }
            String sizesText = required(file, f, "sizes");
            String[] sw = words(sizesText);
            if (sw.length != dim) {
                throw new FileFormatException(file, "sizes '" + sizesText + "' has " + sw.length + " numbers, dimension is " + dim);
            }
            long[] sizes = new long[dim];
            for (int a = 0; a < dim; a++) {
                sizes[a] = parseLong(file, "sizes", sw[a], 1, Long.MAX_VALUE);
            }
            String[] kinds = perAxis(file, f, "kinds", dim);
            String[] directionWords = null;
            if (f.containsKey("spacedirections")) {
                List<String> d = directionEntries(f);
                if (d.size() != dim) {
                    throw new FileFormatException(file, "space directions has " + d.size() + " entries, dimension is " + dim);
                }
                directionWords = d.toArray(new String[0]);
            }
            double[] timeFromSpace = null;
            if (dim == 4 && directionWords != null && spaceDimension(file, f) == 4) {
                // as ITK writes any 4D image: a space of four dimensions, the time axis's direction (0, 0, 0, dt), the
                // others' with no time part, and a 4D origin; read as three spatial axes and time
                f = new java.util.HashMap<>(f);
                kinds = kinds != null ? kinds.clone() : null;
                directionWords = directionWords.clone();
                timeFromSpace = timeAsAFourthSpaceDimension(file, f, kinds, directionWords);
            }
            int other = nonSpatialAxis(file, dim, kinds, directionWords);
            Role role = Role.NONE;
            int extra = 1;
            int[] spatial = {0, 1, 2};
            if (other >= 0) {
                if (other == 1 || other == 2) {
                    throw new FileFormatException(file, "axis " + (other + 1) + " is not spatial: only the first or the last axis of a 4D file may be");
                }
                String kind = kinds == null ? "???" : kinds[other].toLowerCase(Locale.ROOT);
                boolean time = timeFromSpace != null || kind.equals("time") || (other == 3 && (kind.equals("???") || kind.equals("none")));
                role = other == 0 ? (time ? Role.TIME_FIRST : Role.COMPONENTS_FIRST) : (time ? Role.TIME_LAST : Role.COMPONENTS_LAST);
                long limit = time ? MAX_STEPS : MAX_COMPONENTS;
                if (sizes[other] > limit) {
                    throw new FileFormatException(file, String.format(Locale.ROOT, "axis %d has %d %s, more than %d", other + 1, sizes[other],
                            time ? "time steps" : "components", limit));
                }
                extra = (int) sizes[other];
                spatial = other == 0 ? new int[] {1, 2, 3} : new int[] {0, 1, 2};
            }
            long n = FieldDecoder.voxelCount(file, sizes[spatial[0]], sizes[spatial[1]], sizes[spatial[2]]);
            int[] dims = {(int) sizes[spatial[0]], (int) sizes[spatial[1]], (int) sizes[spatial[2]]};
            long totalBytes;
            try {
                totalBytes = Math.multiplyExact(Math.multiplyExact(n, extra), (long) type.bytesPerSample());
            } catch (ArithmeticException e) {
                throw new FileFormatException(file, "sizes '" + sizesText + "' give more bytes than a file can hold");
            }
            Grid grid = NrrdReader.grid(file, f, dim, spatial, dims, directionWords);
            double[] times = new double[] {0};
            if (timeFromSpace != null) {
                times = new double[extra];
                for (int t = 0; t < extra; t++) {
                    times[t] = timeFromSpace[0] + t * timeFromSpace[1];
                }
            } else if (role == Role.TIME_FIRST || role == Role.TIME_LAST) {
                times = NrrdReader.times(file, f, dim, other, extra);
            }
            String name = f.containsKey("content") && !f.get("content").isBlank() ? f.get("content").trim()
                    : f.containsKey("datafile") ? "ImageFile" : "ImageScalars";

            long lineSkip = f.containsKey("lineskip") ? parseLong(file, "line skip", f.get("lineskip"), 0, Long.MAX_VALUE) : 0;
            long byteSkip = f.containsKey("byteskip") ? parseLong(file, "byte skip", f.get("byteskip"), -1, Long.MAX_VALUE) : 0;
            if (byteSkip == -1 && encoding != Encoding.RAW) {
                throw new FileFormatException(file, "byte skip -1 is only defined for raw encoding, not " + encoding.label);
            }

            List<Piece> pieces;
            long pieceBytes;
            boolean attached = !f.containsKey("datafile");
            if (attached) {
                if (h.endedAtEof()) {
                    throw new FileFormatException(file, "no data: the header has no 'data file' and no blank line followed by attached data");
                }
                pieces = List.of(new Piece(file, h.dataStart()));
                pieceBytes = totalBytes;
            } else {
                DataFiles df = dataFiles(file, f.get("datafile"), h.list(), dim);
                long count = 1;
                long chunk = (long) type.bytesPerSample();
                for (int a = 0; a < dim; a++) {
                    if (a < df.subdim) {
                        chunk *= sizes[a];
                    } else {
                        count *= sizes[a];
                    }
                }
                if (count != df.names.size()) {
                    throw new FileFormatException(file, String.format(Locale.ROOT, "data file names %d file%s, but sizes '%s' with %d-dimensional pieces need %d",
                            df.names.size(), df.names.size() == 1 ? "" : "s", sizesText, df.subdim, count));
                }
                Path dir = file.toAbsolutePath().getParent();
                pieces = new ArrayList<>();
                for (String s : df.names) {
                    Path p = Path.of(s);
                    Path resolved = p.isAbsolute() ? p : dir.resolve(p);
                    if (!Files.isRegularFile(resolved)) {
                        throw new FileFormatException(file, Files.exists(resolved)
                                ? "data file '" + s + "' (" + resolved + ") " + VolumeIO.notAFile(resolved)
                                : "data file '" + s + "' not found (looked for " + resolved + ")");
                    }
                    pieces.add(new Piece(resolved, 0));
                }
                pieceBytes = chunk;
            }
            Layout layout = new Layout(grid, type, order, encoding, role, extra, times, name, List.copyOf(pieces), pieceBytes,
                    lineSkip, byteSkip, attached);
            layout.checkRawSizes(file);
            return layout;
        }

        /** For raw data a short file is found from its size, before anything is allocated. */
        void checkRawSizes(Path file) throws IOException {
            if (encoding != Encoding.RAW || (lineSkip > 0 && byteSkip != -1)) {
                return;
            }
            for (Piece p : pieces) {
                long available = Files.size(p.path()) - p.start() - Math.max(0, byteSkip);
                if (available < pieceBytes) {
                    throw new FileFormatException(file, String.format(Locale.ROOT, "truncated data%s: expected %d bytes, found %d",
                            in(file, p.path()), pieceBytes, Math.max(0, available)));
                }
            }
        }
    }

    private record DataFiles(List<String> names, int subdim) {
    }

    private static DataFiles dataFiles(Path file, String value, List<String> list, int dim) throws FileFormatException {
        String[] w = words(value);
        if (w.length > 0 && w[0].equals("LIST")) {
            int subdim = dim - 1;
            if (w.length > 2) {
                throw new FileFormatException(file, "data file: LIST takes at most one number (the dimension of each piece): '" + value + "'");
            }
            if (w.length == 2) {
                subdim = (int) parseLong(file, "data file LIST subdimension", w[1], 1, dim);
            }
            if (list == null || list.isEmpty()) {
                throw new FileFormatException(file, "data file: LIST is followed by no file names");
            }
            return new DataFiles(list, subdim);
        }
        Matcher m = DATA_FILE_FORMAT.matcher(value);
        if (value.contains("%") && m.matches()) {
            String format = m.group(1);
            long min = parseLong(file, "data file min", m.group(2), Integer.MIN_VALUE, Integer.MAX_VALUE);
            long max = parseLong(file, "data file max", m.group(3), Integer.MIN_VALUE, Integer.MAX_VALUE);
            long step = parseLong(file, "data file step", m.group(4), Integer.MIN_VALUE, Integer.MAX_VALUE);
            int subdim = m.group(5) == null ? dim - 1 : (int) parseLong(file, "data file subdimension", m.group(5), 1, dim);
            if (step == 0 || Long.signum(max - min) * Long.signum(step) < 0) {
                throw new FileFormatException(file, "data file '" + value + "': step " + step + " does not lead from " + min + " to " + max);
            }
            long count = (max - min) / step + 1;
            if (count > MAX_DATA_FILES) {
                throw new FileFormatException(file, "data file '" + value + "' names " + count + " files, more than " + MAX_DATA_FILES);
            }
            Matcher c = CONVERSION.matcher(format);
            String prefix = null;
            String conversion = null;
            String suffix = null;
            int conversions = 0;
            while (c.find()) {
                conversions++;
                prefix = format.substring(0, c.start());
                conversion = "%" + c.group(1) + c.group(2) + "d";
                suffix = format.substring(c.end());
            }
            if (conversions != 1 || prefix.replace("%%", "").contains("%") || suffix.replace("%%", "").contains("%")) {
                throw new FileFormatException(file, "data file format '" + format + "' must hold exactly one integer conversion such as %03d");
            }
            List<String> names = new ArrayList<>();
            for (long i = 0; i < count; i++) {
                names.add(prefix.replace("%%", "%") + String.format(Locale.ROOT, conversion, min + i * step) + suffix.replace("%%", "%"));
            }
            return new DataFiles(names, subdim);
        }
        if (value.isEmpty()) {
            throw new FileFormatException(file, "data file is empty");
        }
        return new DataFiles(List.of(value), dim);
    }

    private static Encoding encoding(Path file, String s) throws FileFormatException {
        return switch (s.trim().toLowerCase(Locale.ROOT)) {
            case "raw" -> Encoding.RAW;
            case "gzip", "gz" -> Encoding.GZIP;
            case "bzip2", "bz2" -> Encoding.BZIP2;
            case "ascii", "text", "txt" -> Encoding.ASCII;
            case "hex" -> Encoding.HEX;
            default -> throw new FileFormatException(file, "unknown encoding '" + s + "' (raw, gzip, bzip2, ascii or hex)");
        };
    }

    /** The entries of {@code f}'s space directions: each a vector "(x,y,z)" or a word ("none"). */
    private static List<String> directionEntries(Map<String, String> f) {
        List<String> d = new ArrayList<>();
        Matcher m = VECTOR_OR_WORD.matcher(f.get("spacedirections"));
        while (m.find()) {
            d.add(m.group());
        }
        return d;
    }

    /**
     * A 2D file's fields as a 3D file's, one voxel thick along a third axis: one more entry for each per-axis field it
     * gives (size 1, spacing 1, min and max 0, cell centring, kind domain), and in space directions a third axis of unit
     * length, normal to the two (a 2D space's vectors and origin get a third component of 0 first).
     */
    private static Map<String, String> asSheet(Path file, Map<String, String> fields) throws FileFormatException {
        Map<String, String> f = new java.util.HashMap<>(fields);
        String[][] more = {{"sizes", "1"}, {"spacings", "1"}, {"axismins", "0"}, {"axismaxs", "0"}, {"centers", "cell"},
            {"centerings", "cell"}, {"kinds", "domain"}, {"thicknesses", "nan"}};
        for (String[] m : more) {
            if (f.containsKey(m[0])) {
                f.put(m[0], f.get(m[0]).trim() + " " + m[1]);
            }
        }
        if (f.containsKey("spacedirections")) {
            List<String> d = directionEntries(f);
            if (d.size() != 2) {
                throw new FileFormatException(file, "space directions has " + d.size() + " entries, dimension is 2");
            }
            boolean plane = spaceDimension(file, fields) == 2;
            double[][] v = new double[2][];
            for (int a = 0; a < 2; a++) {
                if (d.get(a).equalsIgnoreCase("none")) {
                    throw new FileFormatException(file, "space directions: axis " + (a + 1) + " of a 2D file is 'none'");
                }
                double[] given = vector(file, "space directions", d.get(a), plane ? 2 : 3);
                v[a] = plane ? new double[] {given[0], given[1], 0} : given;
            }
            double[] n = {v[0][1] * v[1][2] - v[0][2] * v[1][1], v[0][2] * v[1][0] - v[0][0] * v[1][2], v[0][0] * v[1][1] - v[0][1] * v[1][0]};
            double len = Math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            if (!(len > 0)) {
                throw new FileFormatException(file, "space directions: the two axes of a 2D file are parallel");
            }
            f.put("spacedirections", String.format(Locale.ROOT, "(%s,%s,%s) (%s,%s,%s) (%s,%s,%s)", v[0][0], v[0][1], v[0][2],
                    v[1][0], v[1][1], v[1][2], n[0] / len, n[1] / len, n[2] / len));
            if (plane) {
                String o = f.get("spaceorigin");
                if (o != null && !o.trim().equalsIgnoreCase("none")) {
                    double[] origin = vector(file, "space origin", o.trim(), 2);
                    f.put("spaceorigin", "(" + origin[0] + "," + origin[1] + ",0)");
                }
                f.put("spacedimension", "3");
            }
        }
        return f;
    }

    /**
     * Rewrites a 4D file in a space of four dimensions (ITK's way) as three spatial axes in a space of three and a time
     * axis: {@code directions} (4-vectors) become the spatial axes' first three components and 'none' for the one axis
     * whose direction is (0, 0, 0, dt); {@code kinds} (if any) name that axis time; {@code f}'s space origin and space
     * dimension become 3D. Returns {time of the first step, dt}.
     */
    private static double[] timeAsAFourthSpaceDimension(Path file, Map<String, String> f, String[] kinds, String[] directions)
            throws FileFormatException {
        int time = -1;
        double[][] v = new double[4][];
        for (int a = 0; a < 4; a++) {
            v[a] = vector(file, "space directions", directions[a], 4);
            boolean timeOnly = v[a][0] == 0 && v[a][1] == 0 && v[a][2] == 0 && v[a][3] != 0;
            if (timeOnly) {
                if (time >= 0) {
                    throw new FileFormatException(file, "space directions: axes " + (time + 1) + " and " + (a + 1) + " both run along time alone");
                }
                time = a;
            }
        }
        if (time < 0) {
            throw new FileFormatException(file, "space directions in a space of four dimensions: no axis runs along the fourth alone,"
                    + " as a time axis (0, 0, 0, dt) does");
        }
        for (int a = 0; a < 4; a++) {
            if (a != time) {
                if (v[a][3] != 0) {
                    throw new FileFormatException(file, "space directions: spatial axis " + (a + 1) + " has a time part (" + v[a][3] + ")");
                }
                directions[a] = "(" + v[a][0] + "," + v[a][1] + "," + v[a][2] + ")";
            }
        }
        directions[time] = "none";
        if (kinds != null) {
            kinds[time] = "time";
        }
        double t0 = 0;
        String o = f.get("spaceorigin");
        if (o != null && !o.trim().equalsIgnoreCase("none")) {
            double[] origin = vector(file, "space origin", o.trim(), 4);
            t0 = origin[3];
            f.put("spaceorigin", "(" + origin[0] + "," + origin[1] + "," + origin[2] + ")");
        }
        f.remove("space");
        f.put("spacedimension", "3");
        return new double[] {t0, v[time][3]};
    }

    /**
     * The axis that is not spatial, from the kinds (anything but domain, space, ??? or none), a {@code none} in the
     * space directions, or the one axis whose kind is ??? or none beside three of domain or space; -1 for a 3D file;
     * for a 4D file that says nothing, the first axis.
     */
    private static int nonSpatialAxis(Path file, int dim, String[] kinds, String[] directions) throws FileFormatException {
        List<Integer> found = new ArrayList<>();
        for (int a = 0; a < dim; a++) {
            boolean byKind = false;
            if (kinds != null) {
                String k = kinds[a].toLowerCase(Locale.ROOT);
                byKind = !(k.equals("domain") || k.equals("space") || k.equals("???") || k.equals("none"));
            }
            boolean byDirection = directions != null && directions[a].equalsIgnoreCase("none");
            if (byKind || byDirection) {
                found.add(a);
            }
        }
        if (dim == 3) {
            if (!found.isEmpty()) {
                throw new FileFormatException(file, "axis " + (found.get(0) + 1) + " is not spatial"
                        + " (kind or space direction): a 3D file of this kind is a 2D image, which VolVis does not show");
            }
            return -1;
        }
        if (found.size() > 1) {
            throw new FileFormatException(file, "axes " + (found.get(0) + 1) + " and " + (found.get(1) + 1)
                    + " are both non-spatial: a 4D file needs three spatial axes");
        }
        if (found.isEmpty()) {
            if (kinds != null) {
                // three axes named spatial (domain or space) and one left unnamed (??? or none, as unu join and make
                // write it): that one is the other axis
                List<Integer> unnamed = new ArrayList<>();
                for (int a = 0; a < dim; a++) {
                    String k = kinds[a].toLowerCase(Locale.ROOT);
                    if (!(k.equals("domain") || k.equals("space"))) {
                        unnamed.add(a);
                    }
                }
                if (unnamed.size() == 1) {
                    return unnamed.get(0);
                }
            }
            if (directions != null) {
                throw new FileFormatException(file, "space directions give four spatial axes: one of a 4D file's axes must be 'none'");
            }
            if (kinds != null && java.util.Arrays.stream(kinds).allMatch(k -> k.equalsIgnoreCase("domain") || k.equalsIgnoreCase("space"))) {
                throw new FileFormatException(file, "kinds give four spatial axes (domain or space): one of a 4D file's axes must be "
                        + "a list, a vector or time");
            }
            return 0;
        }
        return found.get(0);
    }

    private static Grid grid(Path file, Map<String, String> f, int dim, int[] spatial, int[] dims, String[] directions)
            throws FileFormatException {
        int spaceDim = spaceDimension(file, f);
        if (spaceDim != 0 && spaceDim != 3) {
            throw new FileFormatException(file, "space dimension " + spaceDim + " is not supported (only 3)");
        }
        double[] origin = {0, 0, 0};
        // the spatial axes' mins, read once: the origin without space directions, and teem's placing of it below
        double[] axisMin = {Double.NaN, Double.NaN, Double.NaN};
        boolean minsGiven = false;
        if (f.containsKey("spaceorigin")) {
            String s = f.get("spaceorigin").trim();
            if (!s.equalsIgnoreCase("none")) {
                origin = vector(file, "space origin", s, 3);
            }
        } else {
            String[] mins = perAxis(file, f, "axismins", dim);
            if (mins != null && directions == null) {
                minsGiven = true;
                for (int a = 0; a < 3; a++) {
                    axisMin[a] = parseDouble(file, "axis mins", mins[spatial[a]]);
                    origin[a] = Double.isFinite(axisMin[a]) ? axisMin[a] : 0;
                }
            }
        }
        try {
            if (directions != null) {
                double[] linear = new double[9];
                for (int a = 0; a < 3; a++) {
                    String d = directions[spatial[a]];
                    if (d.equalsIgnoreCase("none")) {
                        throw new FileFormatException(file, "space directions: spatial axis " + (spatial[a] + 1) + " is 'none'");
                    }
                    double[] v = vector(file, "space directions", d, 3);
                    for (int r = 0; r < 3; r++) {
                        linear[3 * r + a] = v[r];
                    }
                }
                return Grid.fromAffine(dims, linear, origin);
            }
            double[] spacing = {1, 1, 1};
            String[] sp = perAxis(file, f, "spacings", dim);
            boolean flipped = false;
            for (int a = 0; a < 3; a++) {
                double v = sp == null ? Double.NaN : parseDouble(file, "spacings", sp[spatial[a]]);
                double min = axisMin[a];
                // the span is read only for an axis without a spacing, so that a file whose spacings say it all opens
                // whatever its axis maxs hold, as it did before spans were read
                String[] maxs = !Double.isNaN(v) || !minsGiven ? null : perAxis(file, f, "axismaxs", dim);
                double max = maxs == null ? Double.NaN : parseDouble(file, "axis maxs", maxs[spatial[a]]);
                boolean span = Double.isNaN(v) && Double.isFinite(min) && Double.isFinite(max) && max != min;
                if (span || (Double.isFinite(min) && Double.isFinite(v))) {
                    // teem's rule (nrrdOriginCalculate): the axis holds n cells (the default centring) or n nodes; a
                    // cell's sample lies at its centre, half a spacing in from the axis's min; without a spacing, the
                    // span from min to max holds the n cells, or n - 1 gaps between the nodes
                    String[] centers = perAxis(file, f, f.containsKey("centers") ? "centers" : "centerings", dim);
                    boolean node = centers != null && centers[spatial[a]].equalsIgnoreCase("node");
                    int n = dims[a];
                    if (span) {
                        v = node ? (n > 1 ? (max - min) / (n - 1) : Double.NaN) : (max - min) / n;
                    }
                    if (!node && Double.isFinite(v)) {
                        origin[a] = min + v / 2;
                    }
                }
                spacing[a] = Double.isNaN(v) ? 1 : v;
                flipped |= spacing[a] < 0;
            }
            if (flipped) {
                return Grid.fromAffine(dims, new double[] {spacing[0], 0, 0, 0, spacing[1], 0, 0, 0, spacing[2]}, origin);
            }
            return Grid.of(dims, spacing, origin);
        } catch (IllegalArgumentException e) {
            throw new FileFormatException(file, e.getMessage(), e);
        }
    }

    private static int spaceDimension(Path file, Map<String, String> f) throws FileFormatException {
        int fromSpace = 0;
        if (f.containsKey("space")) {
            String s = f.get("space").trim().toLowerCase(Locale.ROOT);
            fromSpace = switch (s) {
                case "ras", "right-anterior-superior", "las", "left-anterior-superior", "lps", "left-posterior-superior",
                     "scanner-xyz", "3d-right-handed", "3d-left-handed" -> 3;
                case "rast", "right-anterior-superior-time", "last", "left-anterior-superior-time", "lpst",
                     "left-posterior-superior-time", "scanner-xyz-time", "3d-right-handed-time", "3d-left-handed-time" -> 4;
                default -> throw new FileFormatException(file, "unknown space '" + f.get("space") + "'");
            };
        }
        if (f.containsKey("spacedimension")) {
            int d = (int) parseLong(file, "space dimension", f.get("spacedimension"), 1, 16);
            if (fromSpace != 0 && d != fromSpace) {
                throw new FileFormatException(file, "space '" + f.get("space") + "' and space dimension " + d + " disagree");
            }
            return d;
        }
        return fromSpace;
    }

    private static double[] times(Path file, Map<String, String> f, int dim, int axis, int steps) throws FileFormatException {
        double min = Double.NaN;
        double max = Double.NaN;
        double spacing = Double.NaN;
        String[] mins = perAxis(file, f, "axismins", dim);
        String[] maxs = perAxis(file, f, "axismaxs", dim);
        String[] sp = perAxis(file, f, "spacings", dim);
        if (mins != null) {
            min = parseDouble(file, "axis mins", mins[axis]);
        }
        if (maxs != null) {
            max = parseDouble(file, "axis maxs", maxs[axis]);
        }
        if (sp != null) {
            spacing = parseDouble(file, "spacings", sp[axis]);
        }
        double first = Double.isFinite(min) ? min : 0;
        double step = 1;
        if (Double.isFinite(spacing)) {
            step = spacing;
        } else if (Double.isFinite(min) && Double.isFinite(max) && steps > 1) {
            step = (max - min) / (steps - 1);
        }
        if (!(step > 0) || !Double.isFinite(step)) {
            throw new FileFormatException(file, "the time axis (axis " + (axis + 1) + ") must have a positive spacing, not " + step);
        }
        double[] t = new double[steps];
        for (int i = 0; i < steps; i++) {
            t[i] = first + i * step;
        }
        return t;
    }

    // ---------------------------------------------------------------------------------------------
    // small parsers

    private static String required(Path file, Map<String, String> f, String key) throws FileFormatException {
        String v = f.get(key);
        if (v == null || v.isBlank()) {
            throw new FileFormatException(file, "missing " + key);
        }
        return v;
    }

    private static String[] words(String s) {
        String t = s.trim();
        return t.isEmpty() ? new String[0] : t.split("\\s+");
    }

    private static String[] perAxis(Path file, Map<String, String> f, String key, int dim) throws FileFormatException {
        String v = f.get(key);
        if (v == null) {
            return null;
        }
        String[] w = words(v);
        if (w.length != dim) {
            throw new FileFormatException(file, key + " '" + v + "' has " + w.length + " entries, dimension is " + dim);
        }
        return w;
    }

    private static long parseLong(Path file, String key, String s, long min, long max) throws FileFormatException {
        long v;
        try {
            v = Long.parseLong(s.trim());
        } catch (NumberFormatException e) {
            throw new FileFormatException(file, key + " '" + abbreviate(s.trim()) + "' is not a whole number");
        }
        if (v < min || v > max) {
            throw new FileFormatException(file, key + " " + v + " is out of range (" + min + " to " + max + ")");
        }
        return v;
    }

    private static double parseDouble(Path file, String key, String s) throws FileFormatException {
        String t = s.trim().toLowerCase(Locale.ROOT);
        if (t.equals("nan") || t.equals("none") || t.equals("???")) {
            return Double.NaN;
        }
        try {
            return Double.parseDouble(t);
        } catch (NumberFormatException e) {
            throw new FileFormatException(file, key + " has a non-numeric value '" + abbreviate(s) + "'");
        }
    }

    private static double[] vector(Path file, String key, String s, int n) throws FileFormatException {
        String t = s.trim();
        if (!t.startsWith("(") || !t.endsWith(")")) {
            throw new FileFormatException(file, key + " '" + abbreviate(t) + "' is not a vector like (1,0,0)");
        }
        String[] parts = t.substring(1, t.length() - 1).split(",");
        if (parts.length != n) {
            throw new FileFormatException(file, key + " '" + abbreviate(t) + "' needs " + n + " numbers");
        }
        double[] v = new double[n];
        for (int i = 0; i < n; i++) {
            v[i] = parseDouble(file, key, parts[i]);
            if (!Double.isFinite(v[i])) {
                throw new FileFormatException(file, key + " '" + abbreviate(t) + "' has a value that is not a finite number");
            }
        }
        return v;
    }

    private static Map<String, DataType> types() {
        Map<String, DataType> m = new HashMap<>();
        put(m, DataType.CHAR, "signed char", "int8", "int8_t");
        put(m, DataType.BYTE, "uchar", "unsigned char", "uint8", "uint8_t");
        put(m, DataType.SHORT, "short", "short int", "signed short", "signed short int", "int16", "int16_t");
        put(m, DataType.USHORT, "ushort", "unsigned short", "unsigned short int", "uint16", "uint16_t");
        put(m, DataType.INT, "int", "signed int", "int32", "int32_t");
        put(m, DataType.UINT, "uint", "unsigned int", "uint32", "uint32_t");
        put(m, DataType.LONG, "longlong", "long long", "long long int", "signed long long", "signed long long int", "int64", "int64_t");
        put(m, DataType.ULONG, "ulonglong", "unsigned long long", "unsigned long long int", "uint64", "uint64_t");
        put(m, DataType.FLOAT, "float");
        put(m, DataType.DOUBLE, "double");
        return Map.copyOf(m);
    }

    private static void put(Map<String, DataType> m, DataType t, String... names) {
        for (String n : names) {
            m.put(n, t);
        }
    }

    /** Every type name the spec allows, with the type it reads as; for tests. */
    static Map<String, DataType> typeNames() {
        return TYPES;
    }

    // ---------------------------------------------------------------------------------------------
    // reading

    private static final class NrrdDataset implements Dataset {
        private final Path file;
        private final Layout layout;
        private final List<FieldInfo> fields;

        NrrdDataset(Path file, Layout layout) {
            this.file = file;
            this.layout = layout;
            int components = layout.role() == Role.COMPONENTS_FIRST || layout.role() == Role.COMPONENTS_LAST ? layout.extra() : 1;
            this.fields = FieldInfo.offered(layout.name(), layout.type(), components);
        }

        @Override
        public Path file() {
            return file;
        }

        @Override
        public String format() {
            return "nrrd";
        }

        @Override
        public Grid grid() {
            return layout.grid();
        }

        @Override
        public List<FieldInfo> fields() {
            return fields;
        }

        @Override
        public double[] times() {
            return layout.times().clone();
        }

        @Override
        public Volume read(String field, int step, LoadProgress progress) throws IOException {
            FieldInfo f = field(field);
            if (f == null) {
                throw new FileFormatException(file, "has no field '" + field + "' (fields: "
                        + String.join(", ", fields.stream().map(FieldInfo::name).toList()) + ")");
            }
            if (step < 0 || step >= layout.times().length) {
                throw new FileFormatException(file, "has " + layout.times().length + " time step(s), not step " + step);
            }
            try (InputStream in = new DataStream(file, layout)) {
                return decode(f, step, in, progress);
            } catch (FileFormatException | InterruptedIOException e) {
                throw e;
            } catch (IOException | RuntimeException e) {
                throw new FileFormatException(file, "cannot read the data: " + VolumeIO.oneLine(e), e);
            }
        }

        private Volume decode(FieldInfo f, int step, InputStream in, LoadProgress progress) throws IOException {
            Grid grid = layout.grid();
            DataType type = layout.type();
            ByteOrder order = layout.order();
            long volumeBytes = layout.voxels() * type.bytesPerSample();
            FieldInfo scalar = new FieldInfo(f.name(), type, f.array(), 0, 1);
            switch (layout.role()) {
                case NONE, COMPONENTS_FIRST -> {
                    return FieldDecoder.read(file, grid, f, type, order, in, progress);
                }
                case TIME_FIRST -> {
                    // step t of each voxel's tuple is picked just like a component
                    return FieldDecoder.read(file, grid, new FieldInfo(f.name(), type, f.array(), step, layout.extra()), type, order, in, progress);
                }
                case TIME_LAST -> {
                    skipFully(in, step * volumeBytes);
                    return FieldDecoder.read(file, grid, scalar, type, order, in, progress);
                }
                case COMPONENTS_LAST -> {
                    if (f.component() != FieldInfo.MAGNITUDE) {
                        skipFully(in, f.component() * volumeBytes);
                        return FieldDecoder.read(file, grid, scalar, type, order, in, progress);
                    }
                    return magnitudeOfBlocks(f, in, progress);
                }
                default -> throw new IllegalStateException(layout.role().toString());
            }
        }

        /** The magnitude when each component is a whole volume: sum the squares block by block, holding two volumes at most. */
        private Volume magnitudeOfBlocks(FieldInfo f, InputStream in, LoadProgress progress) throws IOException {
            Grid grid = layout.grid();
            int c = layout.extra();
            float[] sum = FieldDecoder.allocate(file, grid, 4 * layout.voxels());
            FieldInfo block = new FieldInfo(f.name(), layout.type(), f.array(), 0, 1);
            for (int k = 0; k < c; k++) {
                int done = k;
                float[] v = FieldDecoder.read(file, grid, block, layout.type(), layout.order(), in,
                        x -> progress.update((done + x) / c)).values();
                for (int i = 0; i < sum.length; i++) {
                    sum[i] += v[i] * v[i];
                }
            }
            for (int i = 0; i < sum.length; i++) {
                sum[i] = (float) Math.sqrt(sum[i]);
            }
            return FieldDecoder.fromInterleaved(file, grid, new FieldInfo(f.name(), DataType.FLOAT, f.array(), 0, 1), sum);
        }
    }

    /** Skips n bytes, in bounded steps so that a long skip through a compressed stream can be cancelled. */
    private static void skipFully(InputStream in, long n) throws IOException {
        long left = n;
        while (left > 0) {
            if (Thread.currentThread().isInterrupted()) {
                throw new InterruptedIOException("load cancelled");
            }
            long s = in.skip(Math.min(left, 1 << 20));
            if (s <= 0) {
                if (in.read() < 0) {
                    throw new EOFException("ended " + left + " bytes before the requested data");
                }
                s = 1;
            }
            left -= s;
        }
    }

    /**
     * The decoded samples of all pieces in order, exactly {@code pieceBytes} from each: a piece that
     * ends early is reported as truncated, naming it; faults of the decompressors become
     * {@link FileFormatException}s.
     */
    private static final class DataStream extends BulkInputStream {
        private final Path file;
        private final Layout layout;
        private int next;
        private InputStream current;
        private Path currentPath;
        private long left;

        DataStream(Path file, Layout layout) {
            this.file = file;
            this.layout = layout;
        }

        private boolean ensure() throws IOException {
            while (current == null || left == 0) {
                if (current != null) {
                    current.close();
                    current = null;
                }
                if (next == layout.pieces().size()) {
                    return false;
                }
                Piece p = layout.pieces().get(next++);
                currentPath = p.path();
                current = openPiece(p);
                left = layout.pieceBytes();
            }
            return true;
        }

        private InputStream openPiece(Piece p) throws IOException {
            InputStream raw;
            try {
                raw = Files.newInputStream(p.path());
            } catch (IOException e) {
                throw new FileFormatException(file, "cannot open data file " + p.path() + ": " + VolumeIO.reason(e), e);
            }
            InputStream in = new BufferedInputStream(raw, 1 << 16);
            try {
                Encoding enc = layout.encoding();
                if (enc == Encoding.RAW && layout.byteSkip() == -1) {
                    long size = Files.size(p.path());
                    long from = size - layout.pieceBytes();
                    if (from < p.start()) {
                        throw truncated(p.path(), size - p.start());
                    }
                    skipOrTruncated(in, from, p.path());
                    return in;
                }
                skipOrTruncated(in, p.start(), p.path());
                for (long l = 0; l < layout.lineSkip(); l++) {
                    int b;
                    do {
                        b = in.read();
                    } while (b >= 0 && b != '\n');
                    if (b < 0) {
                        throw new FileFormatException(file, "data file " + p.path().getFileName() + " ends within the "
                                + layout.lineSkip() + " lines of its line skip");
                    }
                }
                boolean text = enc == Encoding.ASCII || enc == Encoding.HEX;
                if (text) {
                    skipBytes(in, p.path());
                }
                InputStream decoded = switch (enc) {
                    case RAW -> in;
                    case GZIP -> guarded(() -> new GZIPInputStream(in, 1 << 16), "gzip", p.path());
                    case BZIP2 -> guarded(() -> new BZip2CompressorInputStream(in, true), "bzip2", p.path());
                    case ASCII -> new AsciiSamples(file, p.path(), in, layout.type());
                    case HEX -> new HexBytes(file, p.path(), in);
                };
                if (!text) {
                    skipBytes(decoded, p.path());
                }
                return decoded;
            } catch (IOException | RuntimeException e) {
                in.close();
                throw e;
            }
        }

        /** The byte skip: of the file's bytes for raw and text encodings, of the decompressed bytes for gzip and bzip2. */
        private void skipBytes(InputStream in, Path path) throws IOException {
            try {
                skipFully(in, layout.byteSkip());
            } catch (EOFException e) {
                throw new FileFormatException(file, "data file " + path.getFileName() + " ends within its byte skip of "
                        + layout.byteSkip(), e);
            }
        }

        private void skipOrTruncated(InputStream in, long n, Path path) throws IOException {
            try {
                skipFully(in, n);
            } catch (EOFException e) {
                throw truncated(path, 0);
            }
        }

        private FileFormatException truncated(Path path, long found) {
            boolean ascii = layout.encoding() == Encoding.ASCII;
            long need = layout.pieceBytes();
            int bps = layout.type().bytesPerSample();
            return new FileFormatException(file, ascii
                    ? String.format(Locale.ROOT, "truncated data%s: expected %d values, found %d", in(file, path), need / bps, found / bps)
                    : String.format(Locale.ROOT, "truncated data%s: expected %d bytes, found %d", in(file, path), need, found));
        }

        @Override
        public int read(byte[] b, int off, int len) throws IOException {
            if (len == 0) {
                return 0;
            }
            if (!ensure()) {
                return -1;
            }
            int r = current.read(b, off, (int) Math.min(len, left));
            if (r < 0) {
                throw truncated(currentPath, layout.pieceBytes() - left);
            }
            left -= r;
            return r;
        }

        @Override
        public long skip(long n) throws IOException {
            long done = 0;
            while (done < n) {
                // whole pieces that lie within the skip need not be opened
                if ((current == null || left == 0) && next < layout.pieces().size() && n - done >= layout.pieceBytes()) {
                    if (current != null) {
                        current.close();
                        current = null;
                    }
                    next++;
                    done += layout.pieceBytes();
                    continue;
                }
                if (!ensure()) {
                    break;
                }
                long s = current.skip(Math.min(n - done, left));
                if (s <= 0) {
                    int b = current.read();
                    if (b < 0) {
                        throw truncated(currentPath, layout.pieceBytes() - left);
                    }
                    s = 1;
                }
                left -= s;
                done += s;
            }
            return done;
        }

        @Override
        public void close() throws IOException {
            if (current != null) {
                current.close();
                current = null;
            }
        }

        /** A decompressor whose every fault, when built or when read, is a {@link FileFormatException} naming the file. */
        private InputStream guarded(IoSupplier<InputStream> make, String what, Path path) throws IOException {
            InputStream d;
            try {
                d = make.get();
            } catch (IOException | RuntimeException e) {
                throw corrupt(what, path, e);
            }
            return new BulkInputStream() {
                @Override
                public int read(byte[] b, int off, int len) throws IOException {
                    try {
                        return d.read(b, off, len);
                    } catch (InterruptedIOException | FileFormatException e) {
                        throw e;
                    } catch (IOException | RuntimeException e) {
                        throw corrupt(what, path, e);
                    }
                }

                @Override
                public void close() throws IOException {
                    d.close();
                }
            };
        }

        private FileFormatException corrupt(String what, Path path, Exception e) {
            return new FileFormatException(file, "corrupt " + what + " data" + in(file, path) + ": " + VolumeIO.oneLine(e), e);
        }
    }

    @FunctionalInterface
    private interface IoSupplier<T> {
        T get() throws IOException;
    }

    /** Text of whitespace- (or comma-) separated numbers, turned into big-endian samples of the file's type. */
    private static final class AsciiSamples extends BulkInputStream {
        private final Path file;
        private final Path path;
        private final InputStream in;
        private final DataType type;
        private final ByteBuffer sample;
        private final StringBuilder token = new StringBuilder();

        AsciiSamples(Path file, Path path, InputStream in, DataType type) {
            this.file = file;
            this.path = path;
            this.in = in;
            this.type = type;
            this.sample = ByteBuffer.allocate(8).order(ByteOrder.BIG_ENDIAN);
            sample.limit(0);
        }

        @Override
        public int read(byte[] b, int off, int len) throws IOException {
            int n = 0;
            while (n < len) {
                if (!sample.hasRemaining() && !nextSample()) {
                    break;
                }
                int k = Math.min(len - n, sample.remaining());
                sample.get(b, off + n, k);
                n += k;
            }
            return n == 0 && len > 0 ? -1 : n;
        }

        private boolean nextSample() throws IOException {
            token.setLength(0);
            int c;
            while ((c = in.read()) >= 0) {
                boolean separator = Character.isWhitespace(c) || c == ',';
                if (separator) {
                    if (token.length() > 0) {
                        break;
                    }
                    continue;
                }
                if (token.length() == MAX_ASCII_TOKEN) {
                    throw new FileFormatException(file, "ascii data in " + path.getFileName() + " holds a word longer than "
                            + MAX_ASCII_TOKEN + " characters, not a number");
                }
                token.append((char) c);
            }
            if (token.length() == 0) {
                return false;
            }
            sample.clear();
            String t = token.toString();
            try {
                if (type.isIntegral()) {
                    long v;
                    try {
                        v = type == DataType.ULONG ? Long.parseUnsignedLong(t) : Long.parseLong(t);
                    } catch (NumberFormatException e) {
                        v = (long) Double.parseDouble(t);
                    }
                    switch (type.bytesPerSample()) {
                        case 1 -> sample.put((byte) v);
                        case 2 -> sample.putShort((short) v);
                        case 4 -> sample.putInt((int) v);
                        default -> sample.putLong(v);
                    }
                } else {
                    double v = FieldDecoder.parseFloating(t);
                    if (type == DataType.FLOAT) {
                        sample.putFloat((float) v);
                    } else {
                        sample.putDouble(v);
                    }
                }
            } catch (NumberFormatException e) {
                throw new FileFormatException(file, "ascii data in " + path.getFileName() + ": '" + abbreviate(t) + "' is not a number");
            }
            sample.flip();
            return true;
        }

        @Override
        public void close() throws IOException {
            in.close();
        }
    }

    /** Two hexadecimal digits per byte, whitespace between them ignored. */
    private static final class HexBytes extends BulkInputStream {
        private final Path file;
        private final Path path;
        private final InputStream in;

        HexBytes(Path file, Path path, InputStream in) {
            this.file = file;
            this.path = path;
            this.in = in;
        }

        @Override
        public int read(byte[] b, int off, int len) throws IOException {
            int n = 0;
            while (n < len) {
                int hi = digit();
                if (hi < 0) {
                    break;
                }
                int lo = digit();
                if (lo < 0) {
                    // an odd digit at the end: the byte it starts is missing, as is the rest
                    break;
                }
                b[off + n++] = (byte) (hi << 4 | lo);
            }
            return n == 0 && len > 0 ? -1 : n;
        }

        private int digit() throws IOException {
            int c;
            do {
                c = in.read();
            } while (c >= 0 && Character.isWhitespace(c));
            if (c < 0) {
                return -1;
            }
            int d = Character.digit(c, 16);
            if (d < 0) {
                throw new FileFormatException(file, "hex data in " + path.getFileName() + " holds '" + (char) c + "', not a hexadecimal digit");
            }
            return d;
        }

        @Override
        public void close() throws IOException {
            in.close();
        }
    }
}
