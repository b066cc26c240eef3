<additional>
    <!-- rural traffic at up to 12 m/s; UAVs fly at up to 25 m/s -->
    <vType id="car" vClass="passenger" maxSpeed="12.0" accel="2.0" decel="4.5" sigma="0.5" length="4.5"/>
</additional>
