package volvis.io;

import java.io.BufferedInputStream;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.InterruptedIOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import volvis.volume.DataType;
import volvis.volume.Grid;
import volvis.volume.Volume;

/**
 * Reads VTK XML image data ({@code .vti}): every encoding VTK writes (ascii, inline base64 binary,
 * appended raw, appended base64), uncompressed or in blocks compressed by zlib, LZ4 or LZMA, with
 * UInt32 or UInt64 header words, in either byte order, of every scalar type, with several point-data
 * arrays (each a field; a vector array offered per component and as magnitude), and the grid's
 * {@code Origin}, {@code Spacing}, {@code Direction} and a {@code WholeExtent} that need not start at 0.
 *
 * <p>The XML is parsed with the JDK's StAX, DTDs and external entities off (a document with a DTD is
 * refused). Appended raw data is not XML, so only the bytes before {@code <AppendedData>} are parsed,
 * and the arrays are then read from their offsets directly: opening reads the header only, and
 * reading a field reads that field's bytes only. Limits: one piece (as VTK's writers make for image
 * data); cell data is not offered (the renderer draws point samples).
 */
public final class VtiReader {
    private static final byte[] APPENDED_TAG = "<AppendedData".getBytes(StandardCharsets.US_ASCII);

    private VtiReader() {
    }

    /** True if {@code head}, the first bytes of a file, look like a VTK XML file. */
    static boolean looksLikeVtkXml(byte[] head) {
        String s = new String(head, StandardCharsets.ISO_8859_1);
        return s.contains("<VTKFile");
    }

    private record ArrayInfo(String name, DataType type, int components, String format, long offset, int ordinal) {
    }

    /** What the XML before the data says. */
    private static final class Header {
        /** Point-data arrays of VTK types that hold no numbers to render (Bit, String), left out: "mask (Bit)". */
        final List<String> skipped = new ArrayList<>();
        String type;
        ByteOrder order = ByteOrder.LITTLE_ENDIAN;
        int wordSize = 4;
        BlockStream.Compressor compressor = BlockStream.Compressor.NONE;
        long[] wholeExtent;
        long[] pieceExtent;
        int pieces;
        double[] origin = {0, 0, 0};
        double[] spacing = {1, 1, 1};
        double[] direction = Grid.identity();
        final List<ArrayInfo> arrays = new ArrayList<>();
        /** File position of the first byte after the appended data's '_', or −1. */
        long appendedStart = -1;
        boolean appendedBase64;
        long fileSize;
        Grid grid;
    }

    public static Dataset open(Path file) throws IOException {
        Header h = header(file);
        List<FieldInfo> fields = new ArrayList<>();
        for (ArrayInfo a : h.arrays) {
            fields.addAll(FieldInfo.offered(a.name, a.type, a.components));
        }
        List<FieldInfo> offered = List.copyOf(fields);
        return new Dataset() {
            @Override
            public Path file() {
                return file;
            }

            @Override
            public String format() {
                return "vti";
            }

            @Override
            public Grid grid() {
                return h.grid;
            }

            @Override
            public List<FieldInfo> fields() {
                return offered;
            }

            @Override
            public double[] times() {
                return new double[] {0};
            }

            @Override
            public Volume read(String field, int step, LoadProgress progress) throws IOException {
                FieldInfo f = field(field);
                if (f == null || step != 0) {
                    throw new FileFormatException(file, f == null ? "no field '" + field + "'" : "has one time step, not step " + step);
                }
                ArrayInfo a = h.arrays.stream().filter(x -> x.name.equals(f.array())).findFirst().orElseThrow();
                try {
                    return readArray(file, h, a, f, progress);
                } catch (FileFormatException | InterruptedIOException e) {
                    throw e;
                } catch (IOException | RuntimeException e) {
                    throw new FileFormatException(file, "cannot read array '" + a.name + "': " + VolumeIO.oneLine(e), e);
                }
            }
        };
    }

    // ---- header

    private static Header header(Path file) throws IOException {
        Header h = new Header();
        byte[] xml;
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.READ)) {
            h.fileSize = ch.size();
            long tag = indexOf(ch, APPENDED_TAG);
            if (tag >= 0) {
                long gt = indexOf(ch, new byte[] {'>'}, tag);
                long underscore = gt < 0 ? -1 : indexOf(ch, new byte[] {'_'}, gt);
                if (underscore < 0) {
                    throw new FileFormatException(file, "the appended data has no '_' marking its start");
                }
                String startTag = new String(readBytes(ch, tag, (int) Math.min(gt - tag + 1, 4096)), StandardCharsets.ISO_8859_1);
                h.appendedBase64 = startTag.contains("\"base64\"") || startTag.contains("'base64'");
                if (!h.appendedBase64 && !(startTag.contains("\"raw\"") || startTag.contains("'raw'"))) {
                    throw new FileFormatException(file, "unknown appended data encoding in " + startTag.trim() + " (raw or base64)");
                }
                h.appendedStart = underscore + 1;
                if (tag > 64L << 20) {
                    throw new FileFormatException(file, "the XML before the appended data is larger than 64 MB");
                }
                // the XML before the appended data; only the VTKFile element is open there in VTK's layout
                byte[] before = readBytes(ch, 0, (int) tag);
                byte[] close = "</VTKFile>".getBytes(StandardCharsets.US_ASCII);
                xml = new byte[before.length + close.length];
                System.arraycopy(before, 0, xml, 0, before.length);
                System.arraycopy(close, 0, xml, before.length, close.length);
            } else {
                xml = null;
            }
        }
        try (InputStream in = xml != null ? new ByteArrayInputStream(xml)
                : new BufferedInputStream(java.nio.file.Files.newInputStream(file), 1 << 16)) {
            XMLStreamReader r = xmlReader(file, in);
            parseHeader(file, r, h);
        } catch (XMLStreamException e) {
            throw new FileFormatException(file, "not well-formed XML: " + xmlMessage(e), e);
        }
        if (h.type == null) {
            throw new FileFormatException(file, "no VTKFile element: not a VTK XML file");
        }
        if (h.wholeExtent == null) {
            throw new FileFormatException(file, "the ImageData element has no WholeExtent");
        }
        if (h.pieces != 1) {
            throw new FileFormatException(file, h.pieces == 0 ? "the image data has no Piece" : "the image data has " + h.pieces
                    + " pieces; VolVis reads files of one piece (VTK's writers' default)");
        }
        if (h.pieceExtent != null && !java.util.Arrays.equals(h.pieceExtent, h.wholeExtent)) {
            throw new FileFormatException(file, "the piece's Extent differs from the WholeExtent");
        }
        long[] e = h.wholeExtent;
        long nx = e[1] - e[0] + 1;
        long ny = e[3] - e[2] + 1;
        long nz = e[5] - e[4] + 1;
        FieldDecoder.voxelCount(file, nx, ny, nz);
        if (nx > Integer.MAX_VALUE || ny > Integer.MAX_VALUE || nz > Integer.MAX_VALUE) {
            throw new FileFormatException(file, "extent too large");
        }
        if (h.arrays.isEmpty()) {
            throw new FileFormatException(file, h.skipped.isEmpty() ? "the image data has no point-data arrays"
                    : "the image data has no point-data arrays of numbers, only " + String.join(", ", h.skipped));
        }
        try {
            // a Direction whose columns are not orthonormal (scaled, sheared) is taken as VTK takes it, world = origin
            // + D (i sx, j sy, k sz), and made a grid as the other formats' affines are (Grid.fromAffine)
            double[] spacing = h.spacing.clone();
            double[] direction = h.direction.clone();
            // a negative spacing (older pipelines flipped an axis so) is VTK's: the points run the other way along that
            // axis, which is its direction's column turned round with the spacing's size
            for (int a = 0; a < 3; a++) {
                if (spacing[a] < 0) {
                    spacing[a] = -spacing[a];
                    for (int r = 0; r < 3; r++) {
                        direction[3 * r + a] = 0.0 - direction[3 * r + a];
                    }
                }
            }
            if (!Grid.isOrthonormal(direction) && spacing[0] > 0 && spacing[1] > 0 && spacing[2] > 0) {
                double[] linear = new double[9];
                for (int r = 0; r < 3; r++) {
                    for (int a = 0; a < 3; a++) {
                        linear[3 * r + a] = direction[3 * r + a] * spacing[a];
                    }
                }
                Grid affine = Grid.fromAffine(new int[] {1, 1, 1}, linear, h.origin);
                spacing = affine.spacing();
                direction = affine.direction();
            }
            // VTK's origin is that of index (0, 0, 0); the grid's is that of the extent's first point
            Grid g0 = new Grid(new int[] {1, 1, 1}, spacing, h.origin, direction);
            double[] first = g0.worldFromVoxel((double) e[0], (double) e[2], (double) e[4]);
            h.grid = new Grid(new int[] {(int) nx, (int) ny, (int) nz}, spacing, first, direction);
        } catch (IllegalArgumentException ex) {
            throw new FileFormatException(file, ex.getMessage(), ex);
        }
        return h;
    }

    static XMLStreamReader xmlReader(Path file, InputStream in) throws XMLStreamException {
        XMLInputFactory f = XMLInputFactory.newFactory();
        f.setProperty(XMLInputFactory.SUPPORT_DTD, false);
        f.setProperty(XMLInputFactory.IS_SUPPORTING_EXTERNAL_ENTITIES, false);
        f.setProperty(XMLInputFactory.IS_REPLACING_ENTITY_REFERENCES, false);
        f.setProperty(XMLInputFactory.IS_COALESCING, false);
        // decoded here, not by the parser: the JDK's parser prints "[Fatal Error]" to stderr on a bad
        // byte, and a damaged file must give one line only (ours)
        java.nio.charset.CharsetDecoder utf8 = java.nio.charset.StandardCharsets.UTF_8.newDecoder()
                .onMalformedInput(java.nio.charset.CodingErrorAction.REPORT)
                .onUnmappableCharacter(java.nio.charset.CodingErrorAction.REPORT);
        return f.createXMLStreamReader(new java.io.BufferedReader(new java.io.InputStreamReader(in, utf8), 1 << 16));
    }

    static String xmlMessage(XMLStreamException e) {
        for (Throwable c = e; c != null; c = c.getCause() != c ? c.getCause() : null) {
            if (c instanceof java.nio.charset.CharacterCodingException) {
                return "a byte that is not UTF-8 text" + (e.getLocation() != null ? " (line " + e.getLocation().getLineNumber() + ")" : "");
            }
        }
        String m = e.getMessage() == null ? "" : e.getMessage();
        // the JDK's messages start with "ParseError at [row,col]:[r,c]\nMessage: ..."
        int at = m.indexOf("Message:");
        String text = at >= 0 ? m.substring(at + 8) : m;
        String where = e.getLocation() != null ? " (line " + e.getLocation().getLineNumber() + ")" : "";
        return text.replaceAll("\\s+", " ").trim() + where;
    }

    private static void parseHeader(Path file, XMLStreamReader r, Header h) throws XMLStreamException, FileFormatException {
        boolean inPointData = false;
        int depthInArray = 0;
        while (r.hasNext()) {
            int ev = r.next();
            if (ev == XMLStreamConstants.DTD) {
                throw new FileFormatException(file, "has a DOCTYPE; VTK files have none (refused: entity expansion)");
            }
            if (ev == XMLStreamConstants.ENTITY_REFERENCE) {
                throw new FileFormatException(file, "refers to an entity '" + r.getLocalName() + "'; VTK files have none");
            }
            if (ev == XMLStreamConstants.START_ELEMENT) {
                if (depthInArray > 0) {
                    depthInArray++;
                    continue;
                }
                switch (r.getLocalName()) {
                    case "VTKFile" -> vtkFile(file, r, h);
                    case "ImageData" -> {
                        requireType(file, h);
                        h.wholeExtent = longs(file, r, "WholeExtent", 6, null);
                        h.origin = doubles(file, r, "Origin", 3, h.origin);
                        h.spacing = doubles(file, r, "Spacing", 3, h.spacing);
                        h.direction = doubles(file, r, "Direction", 9, h.direction);
                    }
                    case "Piece" -> {
                        h.pieces++;
                        h.pieceExtent = longs(file, r, "Extent", 6, h.wholeExtent);
                    }
                    case "PointData" -> inPointData = true;
                    case "DataArray" -> {
                        if (inPointData && h.pieces == 1) {
                            ArrayInfo info = arrayInfo(file, r, h.arrays.size() + h.skipped.size());
                            if (info != null) {
                                h.arrays.add(info);
                            } else {
                                h.skipped.add(attr(r, "Name") + " (" + attr(r, "type") + ")");
                            }
                        }
                        depthInArray = 1;
                    }
                    default -> {
                    }
                }
            } else if (ev == XMLStreamConstants.END_ELEMENT) {
                if (depthInArray > 0) {
                    depthInArray--;
                } else if (r.getLocalName().equals("PointData")) {
                    inPointData = false;
                }
            }
        }
    }

    private static void requireType(Path file, Header h) throws FileFormatException {
        if (h.type == null) {
            throw new FileFormatException(file, "ImageData outside a VTKFile element");
        }
    }

    private static void vtkFile(Path file, XMLStreamReader r, Header h) throws FileFormatException {
        h.type = attr(r, "type");
        if (!"ImageData".equals(h.type)) {
            throw new FileFormatException(file, "is VTK " + (h.type == null ? "data of no type" : h.type)
                    + ", not ImageData; VolVis reads image data (.vti)");
        }
        String bo = attr(r, "byte_order");
        if (bo == null || bo.equals("LittleEndian")) {
            h.order = ByteOrder.LITTLE_ENDIAN;
        } else if (bo.equals("BigEndian")) {
            h.order = ByteOrder.BIG_ENDIAN;
        } else {
            throw new FileFormatException(file, "unknown byte_order '" + bo + "' (LittleEndian, BigEndian)");
        }
        String ht = attr(r, "header_type");
        if (ht == null || ht.equals("UInt32")) {
            h.wordSize = 4;
        } else if (ht.equals("UInt64")) {
            h.wordSize = 8;
        } else {
            throw new FileFormatException(file, "unknown header_type '" + ht + "' (UInt32, UInt64)");
        }
        h.compressor = BlockStream.Compressor.of(file, attr(r, "compressor"));
    }

    private static ArrayInfo arrayInfo(Path file, XMLStreamReader r, int ordinal) throws FileFormatException {
        String name = attr(r, "Name");
        if (name == null || name.isBlank()) {
            name = "array" + ordinal;
        }
        String t = attr(r, "type");
        DataType type = t == null ? null : switch (t) {
            case "Int8", "Char" -> DataType.CHAR;
            case "UInt8", "UnsignedChar" -> DataType.BYTE;
            case "Int16", "Short" -> DataType.SHORT;
            case "UInt16", "UnsignedShort" -> DataType.USHORT;
            case "Int32", "Int" -> DataType.INT;
            case "UInt32", "UnsignedInt" -> DataType.UINT;
            case "Int64", "Long", "LongLong" -> DataType.LONG;
            case "UInt64", "UnsignedLong", "UnsignedLongLong" -> DataType.ULONG;
            case "Float32", "Float" -> DataType.FLOAT;
            case "Float64", "Double" -> DataType.DOUBLE;
            default -> null;
        };
        if (type == null && ("Bit".equals(t) || "String".equals(t))) {
            // VTK's own types that hold no values to render (a bit mask, labels): left out, the file's other arrays read
            return null;
        }
        if (type == null) {
            throw new FileFormatException(file, "array '" + name + "' has unknown type '" + t
                    + "' (Int8 .. UInt64, Float32, Float64)");
        }
        String nc = attr(r, "NumberOfComponents");
        int components = 1;
        if (nc != null) {
            try {
                components = Integer.parseInt(nc.trim());
            } catch (NumberFormatException e) {
                components = -1;
            }
            if (components < 1 || components > 64) {
                throw new FileFormatException(file, "array '" + name + "' has NumberOfComponents '" + nc + "' (1 to 64)");
            }
        }
        String format = attr(r, "format");
        if (format == null || !(format.equals("ascii") || format.equals("binary") || format.equals("appended"))) {
            throw new FileFormatException(file, "array '" + name + "' has unknown format '" + format + "' (ascii, binary, appended)");
        }
        long offset = -1;
        if (format.equals("appended")) {
            String o = attr(r, "offset");
            try {
                offset = Long.parseLong(o == null ? "" : o.trim());
            } catch (NumberFormatException e) {
                offset = -1;
            }
            if (offset < 0) {
                throw new FileFormatException(file, "appended array '" + name + "' has no valid offset ('" + o + "')");
            }
        }
        return new ArrayInfo(name, type, components, format, offset, ordinal);
    }

    private static String attr(XMLStreamReader r, String name) {
        return r.getAttributeValue(null, name);
    }

    private static long[] longs(Path file, XMLStreamReader r, String name, int n, long[] dflt) throws FileFormatException {
        double[] d = doubles(file, r, name, n, null);
        if (d == null) {
            return dflt;
        }
        long[] out = new long[n];
        for (int i = 0; i < n; i++) {
            if (d[i] != Math.rint(d[i]) || Math.abs(d[i]) > 1e15) {
                throw new FileFormatException(file, name + " needs whole numbers: '" + attr(r, name) + "'");
            }
            out[i] = (long) d[i];
        }
        for (int a = 0; a < n; a += 2) {
            if (n == 6 && out[a + 1] < out[a]) {
                throw new FileFormatException(file, name + " is empty along axis " + (a / 2 + 1) + ": '" + attr(r, name) + "'");
            }
        }
        return out;
    }

    private static double[] doubles(Path file, XMLStreamReader r, String name, int n, double[] dflt) throws FileFormatException {
        String s = attr(r, name);
        if (s == null) {
            return dflt;
        }
        String[] parts = s.trim().split("\\s+");
        if (parts.length != n) {
            throw new FileFormatException(file, name + " needs " + n + " numbers: '" + s + "'");
        }
        double[] out = new double[n];
        for (int i = 0; i < n; i++) {
            try {
                out[i] = Double.parseDouble(parts[i]);
            } catch (NumberFormatException e) {
                throw new FileFormatException(file, name + " has a non-numeric value '" + parts[i] + "'");
            }
            if (!Double.isFinite(out[i])) {
                throw new FileFormatException(file, name + " has a non-finite value '" + parts[i] + "'");
            }
        }
        return out;
    }

    // ---- data

    private static Volume readArray(Path file, Header h, ArrayInfo a, FieldInfo f, LoadProgress progress) throws IOException {
        long needed = h.grid.voxelCount() * a.components * a.type.bytesPerSample();
        if (a.format.equals("appended")) {
            if (h.appendedStart < 0) {
                throw new FileFormatException(file, "array '" + a.name + "' is appended, but the file has no AppendedData");
            }
            try (FileChannel ch = FileChannel.open(file, StandardOpenOption.READ)) {
                long at = h.appendedStart + a.offset;
                if (at >= h.fileSize) {
                    throw new FileFormatException(file, String.format(Locale.ROOT,
                            "truncated data: array '%s' starts at byte %d, past the end of the file (%d bytes)", a.name, at, h.fileSize));
                }
                ch.position(at);
                InputStream raw = new BufferedInputStream(Channels.newInputStream(ch), 1 << 16);
                InputStream in;
                long available;
                if (h.appendedBase64) {
                    in = new Base64Stream(untilTag(raw));
                    available = (h.fileSize - at) / 4 * 3 + 3;
                } else {
                    in = raw;
                    available = h.fileSize - at;
                }
                InputStream data = BlockStream.open(file, a.name, in, h.compressor, h.wordSize, h.order, needed, available);
                return FieldDecoder.read(file, h.grid, f, a.type, h.order, data, progress);
            }
        }
        try (InputStream in = new BufferedInputStream(java.nio.file.Files.newInputStream(file), 1 << 16)) {
            XMLStreamReader r = xmlReader(file, in);
            moveToArray(file, r, a);
            Base64Stream.CharSource text = elementText(r);
            if (a.format.equals("ascii")) {
                return ascii(file, h.grid, a, f, text, progress);
            }
            InputStream data = BlockStream.open(file, a.name, new Base64Stream(text), h.compressor, h.wordSize, h.order,
                    needed, h.fileSize);
            return FieldDecoder.read(file, h.grid, f, a.type, h.order, data, progress);
        } catch (XMLStreamException e) {
            throw new FileFormatException(file, "not well-formed XML: " + xmlMessage(e), e);
        }
    }

    /** Positions {@code r} just inside the start tag of point-data array number {@code a.ordinal}. */
    private static void moveToArray(Path file, XMLStreamReader r, ArrayInfo a) throws XMLStreamException, FileFormatException {
        int seen = 0;
        boolean inPointData = false;
        while (r.hasNext()) {
            int ev = r.next();
            if (ev == XMLStreamConstants.DTD) {
                throw new FileFormatException(file, "has a DOCTYPE; VTK files have none (refused: entity expansion)");
            }
            if (ev == XMLStreamConstants.START_ELEMENT) {
                String n = r.getLocalName();
                if (n.equals("PointData")) {
                    inPointData = true;
                } else if (n.equals("DataArray") && inPointData) {
                    if (seen++ == a.ordinal) {
                        return;
                    }
                    skipElement(r);
                }
            } else if (ev == XMLStreamConstants.END_ELEMENT && r.getLocalName().equals("PointData")) {
                inPointData = false;
            }
        }
        throw new FileFormatException(file, "array '" + a.name + "' not found on reading");
    }

    private static void skipElement(XMLStreamReader r) throws XMLStreamException {
        int depth = 1;
        while (depth > 0 && r.hasNext()) {
            int ev = r.next();
            if (ev == XMLStreamConstants.START_ELEMENT) {
                depth++;
            } else if (ev == XMLStreamConstants.END_ELEMENT) {
                depth--;
            }
        }
    }

    /** The text of the element {@code r} is in, a chunk at a time, skipping child elements (VTK's InformationKey). */
    private static Base64Stream.CharSource elementText(XMLStreamReader r) {
        return new Base64Stream.CharSource() {
            private int textStart;
            private int textEnd;
            private boolean done;

            @Override
            public int read(char[] buf) throws IOException {
                try {
                    while (!done) {
                        if (textStart < textEnd) {
                            int n = r.getTextCharacters(textStart, buf, 0, Math.min(buf.length, textEnd - textStart));
                            textStart += n;
                            return n;
                        }
                        int ev = r.next();
                        if (ev == XMLStreamConstants.CHARACTERS || ev == XMLStreamConstants.CDATA || ev == XMLStreamConstants.SPACE) {
                            // getTextCharacters counts from the event's first character
                            textStart = 0;
                            textEnd = r.getTextLength();
                        } else if (ev == XMLStreamConstants.START_ELEMENT) {
                            skipElement(r);
                        } else if (ev == XMLStreamConstants.END_ELEMENT || ev == XMLStreamConstants.END_DOCUMENT) {
                            done = true;
                        }
                    }
                    return -1;
                } catch (XMLStreamException e) {
                    throw new IOException("not well-formed XML: " + xmlMessage(e), e);
                }
            }
        };
    }

    /** Appended base64 text from {@code in} up to the '<' of the closing tag. */
    private static Base64Stream.CharSource untilTag(InputStream in) {
        return new Base64Stream.CharSource() {
            private final byte[] bytes = new byte[1 << 16];
            private boolean done;

            @Override
            public int read(char[] buf) throws IOException {
                if (done) {
                    return -1;
                }
                int n = in.read(bytes, 0, Math.min(bytes.length, buf.length));
                if (n < 0) {
                    done = true;
                    return -1;
                }
                for (int i = 0; i < n; i++) {
                    char c = (char) (bytes[i] & 0xFF);
                    if (c == '<') {
                        done = true;
                        return i == 0 ? -1 : i;
                    }
                    buf[i] = c;
                }
                return n;
            }
        };
    }

    private static Volume ascii(Path file, Grid grid, ArrayInfo a, FieldInfo f, Base64Stream.CharSource text,
                                LoadProgress progress) throws IOException {
        float[] tuples;
        if (a.components == 1) {
            tuples = FieldDecoder.allocate(file, grid);
        } else {
            long all = grid.voxelCount() * a.components;
            if (all > volvis.volume.MemoryBudget.MAX_ARRAY_LENGTH) {
                throw new FileFormatException(file, "array '" + a.name + "' has more values than VolVis can hold in ascii");
            }
            FieldDecoder.checkFits(file, grid, asciiBytes(grid.voxelCount(), a.components));
            tuples = new float[(int) all];
        }
        long needed = tuples.length;
        char[] buf = new char[1 << 16];
        StringBuilder token = new StringBuilder();
        long count = 0;
        int n;
        while ((n = text.read(buf)) >= 0 && count < needed) {
            // a number may run on into the next chunk: only whitespace ends it
            for (int i = 0; i < n && count < needed; i++) {
                char c = buf[i];
                if (c == ' ' || c == '\n' || c == '\r' || c == '\t') {
                    if (token.length() > 0) {
                        tuples[(int) count++] = number(file, a, token);
                        token.setLength(0);
                    }
                } else {
                    if (token.length() >= 64) { // this character would be the 65th
                        throw new FileFormatException(file, "array '" + a.name + "' has a value longer than 64 characters");
                    }
                    token.append(c);
                }
            }
            if (Thread.currentThread().isInterrupted()) {
                throw new InterruptedIOException("load cancelled");
            }
            progress.update(count / (double) needed);
        }
        if (token.length() > 0 && count < needed) {
            tuples[(int) count++] = number(file, a, token);
        }
        if (count < needed) {
            throw new FileFormatException(file, String.format(Locale.ROOT,
                    "array '%s' has %d values, shorter than the %d its extent needs", a.name, count, needed));
        }
        return FieldDecoder.fromInterleaved(file, grid, f, tuples);
    }

    /**
     * The bytes an ascii array of {@code components} floats a voxel needs while it is read: its tuples and
     * the field picked from them, held together for a moment.
     */
    static long asciiBytes(long voxels, int components) {
        return 4 * (voxels * components) + 4 * voxels;
    }

    private static float number(Path file, ArrayInfo a, CharSequence s) throws FileFormatException {
        double v;
        try {
            v = FieldDecoder.parseFloating(s.toString());
        } catch (NumberFormatException e) {
            throw new FileFormatException(file, "array '" + a.name + "' has a non-numeric value '" + s + "'");
        }
        if (a.type.isIntegral() && !Double.isFinite(v)) {
            // nan and inf are floating-point values; an integer array cannot hold them
            throw new FileFormatException(file, "array '" + a.name + "' of integers has the value '" + s + "'");
        }
        if (a.type.isIntegral() && (v != Math.rint(v) || v < lowest(a.type) || v > highest(a.type))) {
            // what the binary encodings cannot hold either: a fraction, or a value beyond the type's range
            throw new FileFormatException(file, "array '" + a.name + "' of type " + a.type.cName() + " has the value '" + s
                    + "', which that type cannot hold");
        }
        return (float) v;
    }

    /** The least value of an integral {@code t}. */
    private static double lowest(DataType t) {
        return switch (t) {
            case CHAR -> Byte.MIN_VALUE;
            case SHORT -> Short.MIN_VALUE;
            case INT -> Integer.MIN_VALUE;
            case LONG -> Long.MIN_VALUE;
            default -> 0;
        };
    }

    /** The greatest value of an integral {@code t} (for the 64-bit types, as a double rounds it). */
    private static double highest(DataType t) {
        return switch (t) {
            case BYTE -> 255;
            case CHAR -> Byte.MAX_VALUE;
            case SHORT -> Short.MAX_VALUE;
            case USHORT -> 65535;
            case INT -> Integer.MAX_VALUE;
            case UINT -> 4294967295.0;
            case LONG -> 0x1p63;
            case ULONG -> 0x1p64;
            default -> Double.POSITIVE_INFINITY;
        };
    }

    // ---- bytes

    private static long indexOf(FileChannel ch, byte[] pattern) throws IOException {
        return indexOf(ch, pattern, 0);
    }

    /** The first position at or after {@code from} where {@code pattern} occurs, or −1. */
    private static long indexOf(FileChannel ch, byte[] pattern, long from) throws IOException {
        ByteBuffer buf = ByteBuffer.allocate(1 << 16);
        long base = from;
        int keep = 0;
        byte[] window = new byte[buf.capacity() + pattern.length];
        while (true) {
            buf.clear();
            int r = ch.read(buf, base + keep);
            if (r <= 0) {
                return -1;
            }
            buf.flip();
            buf.get(window, keep, r);
            int len = keep + r;
            for (int i = 0; i + pattern.length <= len; i++) {
                int k = 0;
                while (k < pattern.length && window[i + k] == pattern[k]) {
                    k++;
                }
                if (k == pattern.length) {
                    return base + i;
                }
            }
            int carry = Math.min(pattern.length - 1, len);
            System.arraycopy(window, len - carry, window, 0, carry);
            base += len - carry;
            keep = carry;
        }
    }

    private static byte[] readBytes(FileChannel ch, long at, int n) throws IOException {
        ByteBuffer b = ByteBuffer.allocate(n);
        while (b.hasRemaining()) {
            int r = ch.read(b, at + b.position());
            if (r < 0) {
                break;
            }
        }
        return java.util.Arrays.copyOf(b.array(), b.position());
    }

}
