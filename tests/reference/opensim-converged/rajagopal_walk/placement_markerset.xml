<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40600">
	<MarkerSet name="markerset">
		<objects>
			<Marker name="R.Shoulder">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/torso</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0 0.49232458000000001 0.17183845999999997</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>true</fixed>
			</Marker>
			<Marker name="L.Shoulder">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/torso</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0 0.49232458000000001 -0.17183845999999997</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>true</fixed>
			</Marker>
			<Marker name="R.Clavicle">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/torso</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.055665979999999997 0.45345685000000002 0.030253249999999999</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>true</fixed>
			</Marker>
			<Marker name="L.Clavicle">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/torso</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.055665979999999997 0.45345685000000002 -0.030253249999999999</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>true</fixed>
			</Marker>
			<Marker name="R.Biceps">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/humerus_r</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.012690831794233248 -0.15244381621034686 0.029987245239518234</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="R.Elbow">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/humerus_r</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.0109817 -0.30858577000000004 0.038435950000000003</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>true</fixed>
			</Marker>
			<Marker name="R.Forearm">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/ulna_r</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.011364239018881783 -0.15997338780349288 0.037088039928897532</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="R.Wrist">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/radius_r</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>-0.030419100000000001 -0.24335280000000001 0.0060838200000000002</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>true</fixed>
			</Marker>
			<Marker name="L.Biceps">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/humerus_l</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.0054739070641799392 -0.12563647300961867 -0.038876828177489609</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="L.Elbow">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/humerus_l</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.0109817 -0.30858577000000004 -0.038435950000000003</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>true</fixed>
			</Marker>
			<Marker name="L.Forearm">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/ulna_l</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.01992315393038202 -0.15016940131341278 -0.045045569048884904</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="L.Wrist">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/radius_l</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>-0.030419100000000001 -0.24335280000000001 -0.0060838200000000002</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>true</fixed>
			</Marker>
			<Marker name="R.ASIS">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/pelvis</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.016180215163308805 0.030050023731717976 0.15326184979784854</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>true</fixed>
			</Marker>
			<Marker name="L.ASIS">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/pelvis</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.016180215163308805 0.030050023731717976 -0.15326184979784854</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>true</fixed>
			</Marker>
			<Marker name="S2">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/pelvis</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>-0.224033748415045 0.025041686443098315 0</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>true</fixed>
			</Marker>
			<Marker name="R.PSIS">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/pelvis</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>-0.19448174103165966 0.04351811981602105 0.042551177396846052</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="L.PSIS">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/pelvis</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>-0.19513327004125264 0.042167747654947574 -0.049233583946485138</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="R.TH1">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/femur_r</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.054691534886857129 -0.12400047294192362 0.10565188195344277</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="R.TH2">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/femur_r</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>-0.0534694536480112 -0.13665172293578354 0.11033405376719141</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="R.TH3">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/femur_r</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>-0.04955565065096651 -0.26287499762412958 0.08393153695751171</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="R.Knee">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/femur_r</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0 -0.38703199999999999 0.045025999999999997</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>true</fixed>
			</Marker>
			<Marker name="R.SH1">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/tibia_r</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.015655561982308885 -0.098199519547271907 0.073962726658500177</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="R.SH2">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/tibia_r</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.016125765792362745 -0.2105398918011438 0.080369786091447848</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="R.SH3">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/tibia_r</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>-0.068398676030018035 -0.10301418306127674 0.077520785892574218</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="R.SH4">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/tibia_r</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>-0.067805314895561741 -0.22322264176573192 0.076927312031532358</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="R.Ankle">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/tibia_r</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>-0.010470097808987444 -0.42313111447208029 0.051612345799643911</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="R.Toe">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/calcn_r</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.28167839513692439 0.070833271030843054 -0.024697691672484035</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="R.MT5">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/calcn_r</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.17558677696292546 0.030740409020692347 0.071617136279933158</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="R.Heel">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/calcn_r</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>-0.015440025307744243 0.0301751873062613 -0.010841151726710796</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="L.TH1">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/femur_l</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.10427635219611925 -0.11649210289495915 -0.071498503364515908</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="L.TH2">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/femur_l</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.099726855053921926 -0.24668167519416562 -0.049526867185256451</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="L.TH3">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/femur_l</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.010605186133221589 -0.11141586828066607 -0.12301048620727217</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="L.TH4">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/femur_l</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>-0.011061727876027605 -0.24285698602921746 -0.092103317874739576</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="L.Knee">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/femur_l</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0 -0.38703199999999999 -0.045025999999999997</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>true</fixed>
			</Marker>
			<Marker name="L.SH1">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/tibia_l</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.028512525214618167 -0.1022537466286027 -0.045014235617609533</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="L.SH2">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/tibia_l</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>-0.063615882406703073 -0.093884341138897653 -0.074041655386468008</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="L.SH3">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/tibia_l</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>-0.068054850910395981 -0.21066839180711833 -0.070373651385337244</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="L.Ankle">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/tibia_l</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>-0.0010994896206640292 -0.41907801548778717 -0.051088030168496612</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="L.Toe">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/calcn_l</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.27782345199668246 0.065872712686474488 0.020872574425559787</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="L.Heel">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/calcn_l</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>-0.016631625034564557 0.032050863351211878 0.010661528545025889</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
			<Marker name="L.MT5">
				<!--Path to a Component that satisfies the Socket 'parent_frame' of type PhysicalFrame (description: The frame to which this station is fixed.).-->
				<socket_parent_frame>/bodyset/calcn_l</socket_parent_frame>
				<!--The fixed location of the station expressed in its parent frame.-->
				<location>0.17478330651995377 0.032532487218278484 -0.072077455928602485</location>
				<!--Flag (true or false) specifying whether the marker is fixed in its parent frame during the marker placement step of scaling.  If false, the marker is free to move within its parent Frame to match its experimental counterpart.-->
				<fixed>false</fixed>
			</Marker>
		</objects>
		<groups />
	</MarkerSet>
</OpenSimDocument>
