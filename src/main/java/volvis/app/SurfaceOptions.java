package volvis.app;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import picocli.CommandLine.Option;
import volvis.render.ClipPlane;
import volvis.render.CropBox;
import volvis.render.Isosurface;
import volvis.render.RenderSettings;

/** The options of render, bench and figure that say which surfaces are drawn and which part of the volume: --iso, --crop, --clip. */
final class SurfaceOptions {
    @Option(names = "--iso", paramLabel = "V[:#RRGGBB[:A]],...",
            description = "The isosurfaces of --mode iso: values, each with an optional colour and opacity from 0 to 1"
                    + " (default: one opaque white surface at the middle of the value range).")
    String iso;

    @Option(names = "--crop", paramLabel = "X0,X1,Y0,Y1,Z0,Z1",
            description = "Draw only this box, in fractions from 0 to 1 of each grid axis (0 the first voxel, 1 the last), in every mode.")
    String crop;

    @Option(names = "--clip", paramLabel = "NX,NY,NZ,D",
            description = "Keep only where n.(p - c) <= d: n the plane's normal, p in world units along the grid axes, c the volume's centre.")
    String clip;

    /** Sets the isosurfaces, crop box and clipping plane given on {@code b}; a bad value is a {@link RenderOptions.UsageException}. */
    RenderSettings.Builder apply(RenderSettings.Builder b) {
        if (iso != null) {
            b.isosurfaces(parseIsosurfaces(iso));
        }
        if (crop != null) {
            b.crop(parseCrop(crop));
        }
        if (clip != null) {
            b.clip(parseClip(clip));
        }
        return b;
    }

    static List<Isosurface> parseIsosurfaces(String s) {
        List<Isosurface> list = new ArrayList<>();
        for (String item : s.split(",", -1)) {
            String[] parts = item.trim().split(":", -1);
            if (parts.length > 3) {
                throw new RenderOptions.UsageException("--iso takes V[:#RRGGBB[:A]] per surface, not '" + item.trim() + "'");
            }
            double v = number("--iso", "value", parts[0]);
            double r = 1;
            double g = 1;
            double bl = 1;
            if (parts.length > 1) {
                String c = parts[1].trim();
                if (!c.matches("#?[0-9a-fA-F]{6}")) {
                    throw new RenderOptions.UsageException("--iso colour must be #RRGGBB, not '" + c + "'");
                }
                int rgb = Integer.parseInt(c.startsWith("#") ? c.substring(1) : c, 16);
                r = ((rgb >> 16) & 0xFF) / 255.0;
                g = ((rgb >> 8) & 0xFF) / 255.0;
                bl = (rgb & 0xFF) / 255.0;
            }
            double a = parts.length > 2 ? number("--iso", "opacity", parts[2]) : 1;
            if (!(a >= 0 && a <= 1)) {
                throw new RenderOptions.UsageException("--iso opacity must lie in [0, 1]: " + parts[2].trim());
            }
            list.add(new Isosurface(v, r, g, bl, a));
        }
        return list;
    }

    static CropBox parseCrop(String s) {
        double[] f = numbers("--crop", "x0,x1,y0,y1,z0,z1", s, 6);
        try {
            return new CropBox(f[0], f[1], f[2], f[3], f[4], f[5]);
        } catch (IllegalArgumentException e) {
            throw new RenderOptions.UsageException("--crop: " + e.getMessage());
        }
    }

    static ClipPlane parseClip(String s) {
        double[] f = numbers("--clip", "nx,ny,nz,d", s, 4);
        try {
            return new ClipPlane(true, f[0], f[1], f[2], f[3]);
        } catch (IllegalArgumentException e) {
            throw new RenderOptions.UsageException("--clip: " + e.getMessage());
        }
    }

    private static double[] numbers(String option, String form, String s, int count) {
        String[] parts = s.split(",", -1);
        if (parts.length != count) {
            throw new RenderOptions.UsageException(option + " takes " + count + " numbers " + form + ", not '" + s + "'");
        }
        double[] f = new double[count];
        for (int i = 0; i < count; i++) {
            f[i] = number(option, form.split(",")[i], parts[i]);
        }
        return f;
    }

    private static double number(String option, String what, String s) {
        try {
            double v = Double.parseDouble(s.trim());
            if (Double.isFinite(v)) {
                return v;
            }
        } catch (NumberFormatException e) {
            // reported below, with the option's name
        }
        throw new RenderOptions.UsageException(String.format(Locale.ROOT, "%s %s must be a number, not '%s'", option, what, s.trim()));
    }
}
