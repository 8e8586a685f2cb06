package volvis.io;

import java.io.IOException;
import java.io.InputStream;
import java.io.InterruptedIOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import volvis.volume.Grid;
import volvis.volume.Volume;

/**
 * Time series: a ParaView collection ({@code .pvd}: {@code DataSet} elements with a {@code timestep}
 * and a {@code file}, sorted by time), or a folder or glob of numbered files
 * ({@code pv_insitu_300x300x300_14533.vti}, {@code step_0001.vti}: the last number in the name is the
 * step's time). Opening reads the collection and the first step's header; a step's file is opened
 * when that step is first read, and must have the first step's grid and fields, or its read fails
 * with a message naming the step.
 */
public final class SeriesReader {
    private static final Pattern LAST_NUMBER = Pattern.compile("(\\d+)(?!.*\\d)");
    /** A .pvd larger than this is not a collection of file names. */
    private static final long MAX_PVD_BYTES = 64L << 20;

    private SeriesReader() {
    }

    static boolean looksLikePvd(byte[] head) {
        String s = new String(head, java.nio.charset.StandardCharsets.ISO_8859_1);
        return s.contains("<VTKFile") && s.contains("\"Collection\"");
    }

    /** True if {@code path}'s name holds a glob character (* ? [ {). */
    static boolean isGlob(Path path) {
        String s = path.getFileName() == null ? "" : path.getFileName().toString();
        return s.indexOf('*') >= 0 || s.indexOf('?') >= 0 || s.indexOf('[') >= 0 || s.indexOf('{') >= 0;
    }

    /** Opens a ParaView collection. */
    public static Dataset openPvd(Path file) throws IOException {
        if (Files.size(file) > MAX_PVD_BYTES) {
            throw new FileFormatException(file, "is larger than 64 MB: not a ParaView collection");
        }
        record Entry(double time, Path file, int order) {
        }
        List<Entry> entries = new ArrayList<>();
        Path dir = file.toAbsolutePath().getParent();
        try (InputStream in = Files.newInputStream(file)) {
            XMLStreamReader r = VtiReader.xmlReader(file, in);
            boolean collection = false;
            while (r.hasNext()) {
                int ev = r.next();
                if (ev == XMLStreamConstants.DTD) {
                    throw new FileFormatException(file, "has a DOCTYPE; VTK files have none (refused: entity expansion)");
                }
                if (ev != XMLStreamConstants.START_ELEMENT) {
                    continue;
                }
                String n = r.getLocalName();
                if (n.equals("VTKFile")) {
                    String type = r.getAttributeValue(null, "type");
                    if (!"Collection".equals(type)) {
                        throw new FileFormatException(file, "is VTK " + type + ", not a Collection (.pvd)");
                    }
                    collection = true;
                } else if (n.equals("DataSet")) {
                    if (!collection) {
                        throw new FileFormatException(file, "DataSet outside a VTKFile Collection");
                    }
                    String part = r.getAttributeValue(null, "part");
                    if (part != null && !part.isBlank() && !part.trim().equals("0")) {
                        // further parts of a step are pieces of one multi-block dataset: VolVis shows part 0
                        continue;
                    }
                    String name = r.getAttributeValue(null, "file");
                    if (name == null || name.isBlank()) {
                        throw new FileFormatException(file, "a DataSet has no file attribute");
                    }
                    String ts = r.getAttributeValue(null, "timestep");
                    double t;
                    try {
                        t = ts == null ? entries.size() : Double.parseDouble(ts.trim());
                    } catch (NumberFormatException e) {
                        throw new FileFormatException(file, "DataSet '" + name + "' has a non-numeric timestep '" + ts + "'");
                    }
                    if (!Double.isFinite(t)) {
                        throw new FileFormatException(file, "DataSet '" + name + "' has a non-finite timestep '" + ts + "'");
                    }
                    entries.add(new Entry(t, dir.resolve(name).normalize(), entries.size()));
                }
            }
            if (!collection) {
                throw new FileFormatException(file, "no VTKFile Collection element: not a ParaView collection");
            }
        } catch (XMLStreamException e) {
            throw new FileFormatException(file, "not well-formed XML: " + VtiReader.xmlMessage(e), e);
        }
        if (entries.isEmpty()) {
            throw new FileFormatException(file, "the collection lists no DataSet");
        }
        entries.sort(Comparator.comparingDouble(Entry::time).thenComparingInt(Entry::order));
        for (int i = 1; i < entries.size(); i++) {
            if (entries.get(i).time == entries.get(i - 1).time) {
                throw new FileFormatException(file, "two DataSets have timestep " + num(entries.get(i).time) + " ("
                        + entries.get(i - 1).file.getFileName() + ", " + entries.get(i).file.getFileName() + ")");
            }
        }
        return new Series(file, "pvd", entries.stream().map(Entry::file).toList(),
                entries.stream().mapToDouble(Entry::time).toArray());
    }

    /**
     * Opens the numbered files of a folder, or those a glob in the last name of {@code path} matches
     * ({@code run/step_*.vti}), as one series; the last number of each name is its time.
     */
    public static Dataset openNumbered(Path path) throws IOException {
        Path dir;
        String glob;
        if (Files.isDirectory(path)) {
            dir = path;
            glob = "*";
        } else {
            dir = path.toAbsolutePath().getParent();
            glob = path.getFileName().toString();
            if (dir == null || !Files.isDirectory(dir)) {
                throw new FileFormatException(path, "no such folder " + dir);
            }
        }
        record Step(long number, Path file) {
        }
        List<Step> steps = new ArrayList<>();
        String ext = null;
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(dir, glob)) {
            for (Path p : ds) {
                if (!Files.isRegularFile(p) || p.getFileName().toString().startsWith(".")) {
                    continue;
                }
                String e = VolumeIO.extension(p);
                if (!VolumeIO.EXTENSIONS.contains(e) || e.equals("pvd") || e.equals("img") || e.equals("img.gz") || e.equals("raw")) {
                    continue;
                }
                Matcher m = LAST_NUMBER.matcher(p.getFileName().toString());
                if (!m.find()) {
                    continue;
                }
                if (ext == null) {
                    ext = e;
                } else if (!ext.equals(e)) {
                    throw new FileFormatException(path, "holds numbered files of two formats (." + ext + ", ." + e + "); give a glob such as *." + ext);
                }
                long number;
                try {
                    number = Long.parseLong(m.group(1));
                } catch (NumberFormatException ex) {
                    throw new FileFormatException(path, "a step number in " + p.getFileName() + " is too large");
                }
                steps.add(new Step(number, p));
            }
        } catch (IllegalArgumentException e) {
            throw new FileFormatException(path, "bad glob '" + glob + "': " + VolumeIO.oneLine(e));
        }
        if (steps.isEmpty()) {
            throw new FileFormatException(path, "no numbered volume files (" + String.join(", ", VolumeIO.EXTENSIONS.stream()
                    .map(x -> "." + x).toList()) + ") " + (glob.equals("*") ? "in this folder" : "match " + glob));
        }
        steps.sort(Comparator.comparingLong(Step::number));
        for (int i = 1; i < steps.size(); i++) {
            if (steps.get(i).number == steps.get(i - 1).number) {
                throw new FileFormatException(path, "two files have step number " + steps.get(i).number + " ("
                        + steps.get(i - 1).file.getFileName() + ", " + steps.get(i).file.getFileName() + ")");
            }
        }
        return new Series(path, "series", steps.stream().map(Step::file).toList(),
                steps.stream().mapToDouble(s -> s.number).toArray());
    }

    private static String num(double d) {
        return d == Math.rint(d) && Math.abs(d) < 1e15 ? Long.toString((long) d) : Double.toString(d);
    }

    /** Steps that are files of their own, each opened (its header read) when first needed. */
    private static final class Series implements Dataset {
        private final Path file;
        private final String format;
        private final List<Path> files;
        private final double[] times;
        private final Dataset[] opened;
        private final Dataset first;

        Series(Path file, String format, List<Path> files, double[] times) throws IOException {
            this.file = file;
            this.format = format;
            this.files = List.copyOf(files);
            this.times = times;
            this.opened = new Dataset[files.size()];
            this.first = openStep(0);
        }

        private synchronized Dataset openStep(int step) throws IOException {
            Dataset d = opened[step];
            if (d != null) {
                return d;
            }
            Path f = files.get(step);
            String label = "step " + step + " (time " + num(times[step]) + ", " + f.getFileName() + ")";
            if (!Files.exists(f)) {
                throw new FileFormatException(file, label + ": no such file " + f);
            }
            if (VolumeIO.extension(f).equals("pvd")) {
                throw new FileFormatException(file, label + ": a collection inside a collection");
            }
            try {
                d = VolumeIO.openUncached(f);
            } catch (FileFormatException e) {
                throw new FileFormatException(file, label + ": " + e.getMessage(), e);
            }
            if (d.steps() != 1) {
                throw new FileFormatException(file, label + ": has " + d.steps() + " time steps of its own");
            }
            if (step > 0) {
                Grid g = first.grid();
                if (!d.grid().sameAs(g)) {
                    throw new FileFormatException(file, label + ": its grid (" + d.grid().describe()
                            + ") differs from the first step's (" + g.describe() + ")");
                }
                List<String> want = first.fields().stream().map(FieldInfo::name).toList();
                List<String> have = d.fields().stream().map(FieldInfo::name).toList();
                if (!have.containsAll(want)) {
                    List<String> missing = new ArrayList<>(want);
                    missing.removeAll(have);
                    throw new FileFormatException(file, label + ": lacks the field" + (missing.size() > 1 ? "s " : " ")
                            + String.join(", ", missing) + " of the first step");
                }
            }
            opened[step] = d;
            return d;
        }

        @Override
        public Path file() {
            return file;
        }

        @Override
        public String format() {
            return format;
        }

        @Override
        public Grid grid() {
            return first.grid();
        }

        @Override
        public List<FieldInfo> fields() {
            return first.fields();
        }

        @Override
        public double[] times() {
            return Arrays.copyOf(times, times.length);
        }

        @Override
        public String defaultField() {
            return first.defaultField();
        }

        @Override
        public String anatomicalFrame() {
            return first.anatomicalFrame();
        }

        @Override
        public Volume read(String field, int step, LoadProgress progress) throws IOException {
            if (step < 0 || step >= times.length) {
                throw new FileFormatException(file, "no time step " + step + " (steps 0 to " + (times.length - 1) + ")");
            }
            Dataset d = openStep(step);
            try {
                return d.read(field, 0, progress);
            } catch (InterruptedIOException e) {
                throw e;
            } catch (FileFormatException e) {
                throw new FileFormatException(file, "step " + step + " (" + files.get(step).getFileName() + "): " + e.getMessage(), e);
            }
        }
    }
}
