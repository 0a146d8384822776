<?xml version="1.0"?>
<!-- Not a URDF: well-formed XML, but the root element is not <robot>. -->
<robt name="typo"><link name="base_link"/></robt>
