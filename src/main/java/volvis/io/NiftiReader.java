package volvis.io;

import java.io.BufferedInputStream;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.channels.ReadableByteChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.List;
import java.util.Locale;
import java.util.zip.GZIPInputStream;
import volvis.volume.DataType;
import volvis.volume.Grid;
import volvis.volume.Volume;

/**
 * Reads NIfTI-1 and NIfTI-2 images: {@code .nii} and {@code .nii.gz} (header and data in one file,
 * magic {@code n+1} / {@code n+2}), and the {@code .hdr} + {@code .img} pair (magic {@code ni1} /
 * {@code ni2}; either may be gzipped). Gzip is recognised by its magic number, not the name.
 *
 * <p>What is read: the byte order from {@code sizeof_hdr} (348 for NIfTI-1, 540 for NIfTI-2);
 * scalar datatypes uint8, int8, int16, uint16, int32, uint32, int64, uint64, float32 and float64
 * (complex, RGB and float128 are refused); {@code dim[0]} 3 to 7, where {@code dim[4]} counts time
 * steps, {@code dim[5]} components (stored one volume after another, not interleaved: offered as
 * {@code NIFTI:c} and {@code NIFTI:magnitude}) and {@code dim[6..7]} must be 1; {@code vox_offset};
 * {@code scl_slope}/{@code scl_inter} (applied when the slope is non-zero and the pair is not (1, 0);
 * the field is then float). Step t has time {@code toffset + t pixdim[4]}, or t when pixdim[4] is not
 * positive. Extensions between the header and {@code vox_offset} are skipped.
 *
 * <p>Geometry, in NIfTI's world (RAS millimetres, as the header says, not converted): the sform
 * when {@code sform_code > 0}, else the qform when {@code qform_code > 0} (the quaternion of
 * nifti1_io's {@code nifti_quatern_to_mat44}, with qfac = pixdim[0], 0 read as 1), else pixdim[1..3]
 * on the index axes with origin 0. A sheared sform is made orthogonal by {@link Grid#fromAffine}.
 * VTK's reader reports origin 0 and keeps the matrix apart; we fold the translation into the grid's
 * origin, so our origin differs from VTK's while the voxels land where the header puts them.
 */
public final class NiftiReader {
    /** The field's name, as VTK's vtkNIFTIImageReader gives it. */
    static final String FIELD = "NIFTI";
    static final int NIFTI1_HEADER = 348;
    static final int NIFTI2_HEADER = 540;
    /** More steps than this is a corrupt dim[4], not a series (it would also cost a large times array). */
    static final long MAX_STEPS = 1 << 20;
    static final long MAX_COMPONENTS = 1 << 10;
    /** A vox_offset beyond this (a petabyte) is corrupt; the bound keeps offset arithmetic from overflowing. */
    static final double MAX_OFFSET = 0x1p50;

    private NiftiReader() {
    }

    /**
     * True if {@code head}, the first bytes of a file, hold a NIfTI-1 or NIfTI-2 header: sizeof_hdr
     * 348 or 540 in either byte order and the magic that goes with it. Gzipped bytes are inflated as
     * far as they go first, so the first few hundred bytes of a {@code .nii.gz} are enough.
     */
    static boolean looksLikeNifti(byte[] head) {
        byte[] h = head;
        if (DataStreams.isGzip(head)) {
            h = gunzipPrefix(head);
        }
        return kind(h) != null;
    }

    private static byte[] gunzipPrefix(byte[] gz) {
        byte[] out = new byte[NIFTI2_HEADER];
        int n = 0;
        try (InputStream in = new GZIPInputStream(new ByteArrayInputStream(gz))) {
            int r;
            while (n < out.length && (r = in.read(out, n, out.length - n)) > 0) {
                n += r;
            }
        } catch (IOException | RuntimeException e) {
            // a prefix ends mid-stream: keep what was inflated
        }
        return java.util.Arrays.copyOf(out, n);
    }

    /** NIfTI version and byte order of a header's first bytes. */
    private record Kind(int version, ByteOrder order, boolean pair) {
    }

    private static Kind kind(byte[] h) {
        if (h.length < 4) {
            return null;
        }
        for (ByteOrder o : new ByteOrder[] {ByteOrder.LITTLE_ENDIAN, ByteOrder.BIG_ENDIAN}) {
            int size = ByteBuffer.wrap(h, 0, 4).order(o).getInt();
            if (size == NIFTI1_HEADER && h.length >= NIFTI1_HEADER) {
                String m = magic(h, 344);
                if (m.equals("n+1") || m.equals("ni1")) {
                    return new Kind(1, o, m.equals("ni1"));
                }
            } else if (size == NIFTI2_HEADER && h.length >= 12) {
                String m = magic(h, 4);
                if (m.equals("n+2") || m.equals("ni2")) {
                    return new Kind(2, o, m.equals("ni2"));
                }
            }
        }
        return null;
    }

    private static String magic(byte[] h, int at) {
        if (h[at + 3] != 0) {
            return "";
        }
        return new String(h, at, 3, StandardCharsets.ISO_8859_1);
    }

    /** Opens {@code file} (.nii, .nii.gz, .hdr, .img, with or without .gz), reading its header only. */
    public static Dataset open(Path file) throws IOException {
        try {
            return openHeader(file);
        } catch (IOException | RuntimeException e) {
            throw DataStreams.fault(file, "gzip", e);
        }
    }

    private static Dataset openHeader(Path file) throws IOException {
        Path headerFile = file;
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (name.endsWith(".img") || name.endsWith(".img.gz")) {
            headerFile = sibling(file, ".hdr");
            if (headerFile == null) {
                throw new FileFormatException(file, "missing header file: neither "
                        + swapExtension(file, ".hdr").getFileName() + " nor " + swapExtension(file, ".hdr.gz").getFileName()
                        + " is beside it");
            }
        }
        String notFile = VolumeIO.notAFile(headerFile);
        if (notFile != null) {
            throw new FileFormatException(file, notFile);
        }
        byte[] h = readHead(headerFile, NIFTI2_HEADER);
        Kind k = kind(h);
        if (k == null) {
            throw notNifti(headerFile, h);
        }
        // a NIfTI-2 magic is recognised from its first 12 bytes; its header is parsed to byte 540
        int headerBytes = k.version() == 1 ? NIFTI1_HEADER : NIFTI2_HEADER;
        if (h.length < headerBytes) {
            throw new FileFormatException(headerFile, "truncated header: sizeof_hdr says " + headerBytes + " bytes, found " + h.length);
        }
        Header hd = parse(headerFile, ByteBuffer.wrap(h).order(k.order()), k);
        Path dataFile = headerFile;
        if (k.pair()) {
            dataFile = sibling(headerFile, ".img");
            Path img = swapExtension(headerFile, ".img");
            if (dataFile == null && Files.exists(img)) {
                throw new FileFormatException(file, "the data file " + img.getFileName() + " " + VolumeIO.notAFile(img));
            }
            if (dataFile == null) {
                throw new FileFormatException(file, "missing data file: the header says the samples are in a separate "
                        + img.getFileName() + " (or .img.gz), which is not there");
            }
        } else if (hd.voxOffset < (k.version() == 1 ? 352 : 544)) {
            throw new FileFormatException(file, "vox_offset " + hd.voxOffset + " points into the header (a single-file NIfTI-"
                    + k.version() + " needs at least " + (k.version() == 1 ? 352 : 544) + ")");
        }
        long size = Files.size(dataFile);
        boolean gz;
        try (InputStream in = Files.newInputStream(dataFile)) {
            gz = DataStreams.isGzip(in.readNBytes(2));
        }
        if (!gz) {
            long expected = hd.voxOffset + hd.totalBytes;
            if (size < expected) {
                throw new FileFormatException(dataFile, String.format(Locale.ROOT,
                        "truncated data: %s need %d bytes from offset %d, found %d", hd.describe(), hd.totalBytes, hd.voxOffset,
                        Math.max(0, size - hd.voxOffset)));
            }
        }
        return new NiftiDataset(file, dataFile, gz, hd);
    }

    private static FileFormatException notNifti(Path file, byte[] h) {
        if (h.length < 4) {
            return new FileFormatException(file, "not a NIfTI file: " + h.length + " bytes, too short for a header");
        }
        for (ByteOrder o : new ByteOrder[] {ByteOrder.LITTLE_ENDIAN, ByteOrder.BIG_ENDIAN}) {
            int size = ByteBuffer.wrap(h, 0, 4).order(o).getInt();
            if ((size == NIFTI1_HEADER && h.length < NIFTI1_HEADER) || (size == NIFTI2_HEADER && h.length < NIFTI2_HEADER)) {
                return new FileFormatException(file, "truncated header: sizeof_hdr says " + size + " bytes, found " + h.length);
            }
            if (size == NIFTI1_HEADER) {
                return new FileFormatException(file, "not a NIfTI file: sizeof_hdr is 348 but the magic is not n+1 or ni1"
                        + " (an Analyze 7.5 header, which is not supported)");
            }
            if (size == NIFTI2_HEADER) {
                return new FileFormatException(file, "not a NIfTI file: sizeof_hdr is 540 but the magic is not n+2 or ni2");
            }
        }
        return new FileFormatException(file, "not a NIfTI file: sizeof_hdr is "
                + ByteBuffer.wrap(h, 0, 4).order(ByteOrder.LITTLE_ENDIAN).getInt() + ", not 348 or 540 in either byte order");
    }

    /** The first {@code n} bytes of {@code file}, inflated if it is gzipped. */
    private static byte[] readHead(Path file, int n) throws IOException {
        try (InputStream raw = new BufferedInputStream(Files.newInputStream(file))) {
            raw.mark(2);
            byte[] magic = raw.readNBytes(2);
            raw.reset();
            InputStream in = DataStreams.isGzip(magic) ? DataStreams.endAtEof(new GZIPInputStream(raw)) : raw;
            return in.readNBytes(n);
        } catch (NoSuchFileException e) {
            throw new FileFormatException(file, "no such file", e);
        }
    }

    /** {@code file} with its .hdr/.img (and .gz) ending replaced by {@code ext} or {@code ext}.gz, whichever exists. */
    private static Path sibling(Path file, String ext) {
        for (String e : new String[] {ext, ext + ".gz", ext.toUpperCase(Locale.ROOT), ext.toUpperCase(Locale.ROOT) + ".gz"}) {
            Path p = swapExtension(file, e);
            if (Files.isRegularFile(p)) {
                return p;
            }
        }
        return null;
    }

    private static Path swapExtension(Path file, String ext) {
        String s = file.getFileName().toString();
        String lower = s.toLowerCase(Locale.ROOT);
        if (lower.endsWith(".gz")) {
            s = s.substring(0, s.length() - 3);
        }
        int dot = s.lastIndexOf('.');
        if (dot > 0) {
            s = s.substring(0, dot);
        }
        return file.resolveSibling(s + ext);
    }

    /** What the reader keeps of a header. */
    private record Header(int version, ByteOrder order, DataType type, int[] dims, int steps, int components,
                          long voxOffset, double slope, double inter, Grid grid, double[] times, long totalBytes, boolean oriented) {
        long planeBytes() {
            return (long) dims[0] * dims[1] * dims[2] * type.bytesPerSample();
        }

        boolean scaled() {
            return slope != 0 && !(slope == 1 && inter == 0);
        }

        String describe() {
            return String.format(Locale.ROOT, "%d x %d x %d %s%s%s", dims[0], dims[1], dims[2], type.label(),
                    steps > 1 ? " x " + steps + " steps" : "", components > 1 ? " x " + components + " components" : "");
        }

    }

    private static Header parse(Path file, ByteBuffer b, Kind k) throws FileFormatException {
        boolean v1 = k.version() == 1;
        long[] dim = new long[8];
        double[] pixdim = new double[8];
        for (int i = 0; i < 8; i++) {
            dim[i] = v1 ? b.getShort(40 + 2 * i) : b.getLong(16 + 8 * i);
            pixdim[i] = v1 ? b.getFloat(76 + 4 * i) : b.getDouble(104 + 8 * i);
        }
        int datatype = v1 ? b.getShort(70) : b.getShort(12);
        long voxOffsetRaw;
        double voxOffsetF = v1 ? b.getFloat(108) : b.getLong(168);
        double slope = v1 ? b.getFloat(112) : b.getDouble(176);
        double inter = v1 ? b.getFloat(116) : b.getDouble(184);
        double toffset = v1 ? b.getFloat(136) : b.getDouble(216);
        int qformCode = v1 ? b.getShort(252) : b.getInt(344);
        int sformCode = v1 ? b.getShort(254) : b.getInt(348);
        double[] quat = new double[6];
        double[] srow = new double[12];
        for (int i = 0; i < 6; i++) {
            quat[i] = v1 ? b.getFloat(256 + 4 * i) : b.getDouble(352 + 8 * i);
        }
        for (int i = 0; i < 12; i++) {
            srow[i] = v1 ? b.getFloat(280 + 4 * i) : b.getDouble(400 + 8 * i);
        }

        DataType type = dataType(file, datatype);
        long nd = dim[0];
        if (nd < 1 || nd > 7) {
            throw new FileFormatException(file, "dim[0] = " + nd + " is out of range (1 to 7)");
        }
        // a 1D or 2D image is a line or a sheet of voxels, one voxel thick along the axes it lacks (its header's
        // geometry is 3D whatever dim[0] says): a sheet draws as a plane, a line as the warning says
        long[] n = new long[8];
        for (int i = 1; i < 8; i++) {
            n[i] = i <= nd ? dim[i] : 1;
        }
        for (int i = 6; i < 8; i++) {
            if (n[i] != 1) {
                throw new FileFormatException(file, "dim[" + i + "] = " + n[i] + ": only 3 space, 1 time and 1 component dimension are supported");
            }
        }
        for (int i = 1; i <= 3; i++) {
            if (n[i] > Integer.MAX_VALUE) {
                throw new FileFormatException(file, "dim[" + i + "] = " + n[i] + " is too large");
            }
        }
        FieldDecoder.voxelCount(file, n[1], n[2], n[3]);
        if (n[4] < 1 || n[4] > MAX_STEPS) {
            throw new FileFormatException(file, "dim[4] = " + n[4] + " time steps is out of range (1 to " + MAX_STEPS + ")");
        }
        if (n[5] < 1 || n[5] > MAX_COMPONENTS) {
            throw new FileFormatException(file, "dim[5] = " + n[5] + " components is out of range (1 to " + MAX_COMPONENTS + ")");
        }
        if (!(voxOffsetF >= 0 && voxOffsetF < MAX_OFFSET) || voxOffsetF != Math.rint(voxOffsetF)) {
            throw new FileFormatException(file, "vox_offset " + voxOffsetF + " is not a byte offset");
        }
        voxOffsetRaw = (long) voxOffsetF;
        int[] dims = {(int) n[1], (int) n[2], (int) n[3]};
        if (!Double.isFinite(slope) || !Double.isFinite(inter)) {
            // nibabel and nifti1_io read a non-finite scale as "no scaling"
            slope = 0;
            inter = 0;
        }
        Grid grid = grid(file, dims, pixdim, qformCode, sformCode, quat, srow);
        int steps = (int) n[4];
        double[] times = new double[steps];
        double dt = pixdim[4];
        boolean timed = nd >= 4 && dt > 0 && Double.isFinite(dt) && Double.isFinite(toffset);
        for (int t = 0; t < steps; t++) {
            times[t] = timed ? toffset + t * dt : t;
        }
        long total;
        try {
            total = Math.multiplyExact(Math.multiplyExact(dims[0] * (long) dims[1] * dims[2], type.bytesPerSample() * n[4]), n[5]);
        } catch (ArithmeticException e) {
            throw new FileFormatException(file, "dims " + dims[0] + " x " + dims[1] + " x " + dims[2] + " x " + n[4] + " x " + n[5]
                    + " give more bytes than a file can hold");
        }
        return new Header(k.version(), k.order(), type, dims, steps, (int) n[5], voxOffsetRaw, slope, inter, grid, times, total,
                qformCode > 0 || sformCode > 0);
    }

    private static DataType dataType(Path file, int code) throws FileFormatException {
        return switch (code) {
            case 2 -> DataType.BYTE;
            case 4 -> DataType.SHORT;
            case 8 -> DataType.INT;
            case 16 -> DataType.FLOAT;
            case 64 -> DataType.DOUBLE;
            case 256 -> DataType.CHAR;
            case 512 -> DataType.USHORT;
            case 768 -> DataType.UINT;
            case 1024 -> DataType.LONG;
            case 1280 -> DataType.ULONG;
            default -> throw new FileFormatException(file, "datatype " + code + " (" + switch (code) {
                case 0 -> "unknown";
                case 1 -> "binary";
                case 32 -> "complex64";
                case 128 -> "RGB24";
                case 1536 -> "float128";
                case 1792 -> "complex128";
                case 2048 -> "complex256";
                case 2304 -> "RGBA32";
                default -> "not a NIfTI datatype";
            } + ") is not supported (only scalar integer and float types)");
        };
    }

    /**
     * A 2D image's sform often leaves its third column zero (no third axis to place): for an axis one voxel thick whose
     * column is zero, the unit normal of the other two, times its pixdim (or 1), so that the sheet is placed as given.
     */
    private static void sheetAxis(double[] linear, int[] dims, double[] pixdim) {
        for (int a = 0; a < 3; a++) {
            if (dims[a] == 1 && linear[a] == 0 && linear[3 + a] == 0 && linear[6 + a] == 0) {
                int p = (a + 1) % 3;
                int q = (a + 2) % 3;
                double[] n = {linear[3 + p] * linear[6 + q] - linear[6 + p] * linear[3 + q],
                    linear[6 + p] * linear[q] - linear[p] * linear[6 + q],
                    linear[p] * linear[3 + q] - linear[3 + p] * linear[q]};
                double len = Math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
                if (len > 0) {
                    double s = size(pixdim[a + 1]) / len;
                    linear[a] = n[0] * s;
                    linear[3 + a] = n[1] * s;
                    linear[6 + a] = n[2] * s;
                }
            }
        }
    }

    /** pixdim as nifti1_io reads a voxel size: a value that is not positive counts as 1. */
    private static double size(double p) {
        return p > 0 && Double.isFinite(p) ? p : 1;
    }

    private static Grid grid(Path file, int[] dims, double[] pixdim, int qformCode, int sformCode, double[] quat, double[] srow)
            throws FileFormatException {
        try {
            if (sformCode > 0) {
                double[] linear = {srow[0], srow[1], srow[2], srow[4], srow[5], srow[6], srow[8], srow[9], srow[10]};
                sheetAxis(linear, dims, pixdim);
                return Grid.fromAffine(dims, linear, new double[] {srow[3], srow[7], srow[11]});
            }
            double[] spacing = {size(pixdim[1]), size(pixdim[2]), size(pixdim[3])};
            if (qformCode > 0) {
                return Grid.fromAffine(dims, qformLinear(quat[0], quat[1], quat[2], pixdim[0], spacing),
                        new double[] {quat[3], quat[4], quat[5]});
            }
            return Grid.of(dims, spacing, new double[3]);
        } catch (IllegalArgumentException e) {
            throw new FileFormatException(file, (sformCode > 0 ? "sform: " : qformCode > 0 ? "qform: " : "") + e.getMessage(), e);
        }
    }

    /**
     * The qform's world-from-index matrix (row major, spacing folded in): the rotation of the unit
     * quaternion (a, b, c, d), a = sqrt(1 - b² - c² - d²), times diag(dx, dy, qfac dz)
     * (NIfTI-1 header documentation, method 2; nifti1_io's nifti_quatern_to_mat44).
     */
    static double[] qformLinear(double b, double c, double d, double qfac, double[] spacing) {
        double a = 1 - (b * b + c * c + d * d);
        if (a < 1e-7) {
            // b, c, d already make a unit vector (a 180 degree turn): normalise them, as nifti1_io does
            double s = 1 / Math.sqrt(b * b + c * c + d * d);
            b *= s;
            c *= s;
            d *= s;
            a = 0;
        } else {
            a = Math.sqrt(a);
        }
        double xd = spacing[0];
        double yd = spacing[1];
        double zd = qfac < 0 ? -spacing[2] : spacing[2];
        return new double[] {
            (a * a + b * b - c * c - d * d) * xd, 2 * (b * c - a * d) * yd, 2 * (b * d + a * c) * zd,
            2 * (b * c + a * d) * xd, (a * a + c * c - b * b - d * d) * yd, 2 * (c * d - a * b) * zd,
            2 * (b * d - a * c) * xd, 2 * (c * d + a * b) * yd, (a * a + d * d - c * c - b * b) * zd,
        };
    }

    private static final class NiftiDataset implements Dataset {
        private final Path file;
        private final Path dataFile;
        private final boolean gzipped;
        private final Header h;
        private final List<FieldInfo> fields;

        NiftiDataset(Path file, Path dataFile, boolean gzipped, Header h) {
            this.file = file;
            this.dataFile = dataFile;
            this.gzipped = gzipped;
            this.h = h;
            this.fields = FieldInfo.offered(FIELD, h.scaled() ? DataType.FLOAT : h.type, h.components);
        }

        @Override
        public Path file() {
            return file;
        }

        @Override
        public String format() {
            return "nifti";
        }

        @Override
        public String anatomicalFrame() {
            // a qform or sform maps the voxels to scanner or template space, which NIfTI defines as RAS
            return h.oriented() ? "RAS" : null;
        }

        @Override
        public Grid grid() {
            return h.grid;
        }

        @Override
        public List<FieldInfo> fields() {
            return fields;
        }

        @Override
        public double[] times() {
            return h.times.clone();
        }

        @Override
        public Volume read(String field, int step, LoadProgress progress) throws IOException {
            FieldInfo f = field(field);
            if (f == null) {
                throw new FileFormatException(file, "has no field '" + field + "' (fields: "
                        + String.join(", ", fields.stream().map(FieldInfo::name).toList()) + ")");
            }
            if (step < 0 || step >= h.steps) {
                throw new FileFormatException(file, "has " + h.steps + " time step" + (h.steps == 1 ? "" : "s") + ", not step " + step);
            }
            try {
                return decode(f, step, progress);
            } catch (IOException | RuntimeException e) {
                throw DataStreams.fault(dataFile, "gzip", e);
            }
        }

        private Volume decode(FieldInfo f, int step, LoadProgress progress) throws IOException {
            int first = f.component() == FieldInfo.MAGNITUDE ? 0 : f.component();
            int last = f.component() == FieldInfo.MAGNITUDE ? h.components - 1 : f.component();
            boolean magnitude = f.component() == FieldInfo.MAGNITUDE;
            float[] values = FieldDecoder.allocate(dataFile, h.grid, magnitude ? 4 * h.grid.voxelCount() : 0);
            float[] plane = magnitude ? FieldDecoder.allocate(dataFile, h.grid) : values;
            long planeBytes = h.planeBytes();
            try (Source in = open()) {
                for (int c = first; c <= last; c++) {
                    // volumes are stored x, y, z, t, component: component c of step t is volume c * steps + t
                    long start = h.voxOffset + ((long) c * h.steps + step) * planeBytes;
                    long reached = in.seek(start);
                    if (reached < start) {
                        throw new FileFormatException(dataFile, String.format(Locale.ROOT,
                                "truncated data: step %d%s starts at byte %d, but the data end at byte %d",
                                step, h.components > 1 ? " component " + c : "", start, reached));
                    }
                    int done = c - first;
                    int count = last - first + 1;
                    LoadProgress part = x -> progress.update((done + x) / count);
                    long got = SampleDecoder.decode(in.channel(), h.type, h.order, plane, part);
                    if (got < planeBytes) {
                        throw new FileFormatException(dataFile, String.format(Locale.ROOT,
                                "truncated data: %s need %d bytes from offset %d, found %d",
                                h.describe(), h.totalBytes, h.voxOffset, start - h.voxOffset + got));
                    }
                    in.advanced(got);
                    if (h.scaled()) {
                        scale(plane, h.slope, h.inter);
                    }
                    if (magnitude) {
                        for (int i = 0; i < values.length; i++) {
                            values[i] += plane[i] * plane[i];
                        }
                    }
                }
            }
            if (magnitude) {
                for (int i = 0; i < values.length; i++) {
                    values[i] = (float) Math.sqrt(values[i]);
                }
            }
            try {
                return new Volume(f.name(), f.type(), h.grid, values);
            } catch (IllegalArgumentException e) {
                throw new FileFormatException(dataFile, e.getMessage(), e);
            }
        }

        private Source open() throws IOException {
            if (gzipped) {
                InputStream in = DataStreams.endAtEof(new GZIPInputStream(new BufferedInputStream(Files.newInputStream(dataFile), 1 << 16), 1 << 16));
                return new Source(in, null);
            }
            return new Source(null, FileChannel.open(dataFile, StandardOpenOption.READ));
        }
    }

    /**
     * The data file read forwards: a file channel that seeks, or a gzip stream that can only skip.
     * Positions count bytes of the uncompressed file.
     */
    private static final class Source implements AutoCloseable {
        private final InputStream gz;
        private final FileChannel file;
        private final ReadableByteChannel channel;
        private long position;

        Source(InputStream gz, FileChannel file) {
            this.gz = gz;
            this.file = file;
            this.channel = file != null ? file : Channels.newChannel(gz);
        }

        ReadableByteChannel channel() {
            return channel;
        }

        /** Moves to byte {@code to} (not before the current position); returns the position reached. */
        long seek(long to) throws IOException {
            if (file != null) {
                long reached = Math.min(to, file.size());
                file.position(reached);
                position = reached;
            } else {
                position += DataStreams.skip(gz, to - position);
            }
            return position;
        }

        void advanced(long bytes) {
            position += bytes;
        }

        @Override
        public void close() throws IOException {
            channel.close();
        }
    }

    /** value = slope v + inter, the NIfTI scaling (in double, then rounded once to float). */
    private static void scale(float[] v, double slope, double inter) {
        for (int i = 0; i < v.length; i++) {
            v[i] = (float) (slope * v[i] + inter);
        }
    }
}
